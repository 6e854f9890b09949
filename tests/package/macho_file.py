"""Reads what the package test checks in a Mach-O library: a universal (fat)
file's slices, and per slice its CPU, file type, linked dylibs, minimum macOS,
exported symbols (the export trie dyld looks names up in) and where its code
signature lies. Layouts from Apple's <mach-o/loader.h> and <mach-o/fat.h>."""
import struct

FAT_MAGIC = 0xCAFEBABE
FAT_MAGIC_64 = 0xCAFEBABF
MH_MAGIC_64 = 0xFEEDFACF
MH_DYLIB = 6
CPU_TYPES = {0x01000007: "x86_64", 0x0100000C: "arm64"}

LC_REQ_DYLD = 0x80000000
LC_LOAD_DYLIB = 0x0C
LC_LOAD_WEAK_DYLIB = 0x18 | LC_REQ_DYLD
LC_REEXPORT_DYLIB = 0x1F | LC_REQ_DYLD
LC_LAZY_LOAD_DYLIB = 0x20
LC_LOAD_UPWARD_DYLIB = 0x23 | LC_REQ_DYLD
LC_CODE_SIGNATURE = 0x1D
LC_DYLD_INFO = 0x22
LC_DYLD_INFO_ONLY = 0x22 | LC_REQ_DYLD
LC_DYLD_EXPORTS_TRIE = 0x33 | LC_REQ_DYLD
LC_VERSION_MIN_MACOSX = 0x24
LC_BUILD_VERSION = 0x32
PLATFORM_MACOS = 1
DYLIB_COMMANDS = (LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB, LC_LAZY_LOAD_DYLIB, LC_LOAD_UPWARD_DYLIB)


class MachOError(ValueError):
    """The bytes are not the Mach-O this reader understands."""


class Slice:
    """One architecture's image inside the file (offset and size in the file)."""

    def __init__(self, data, offset, size):
        self.data = data
        self.offset = offset
        self.size = size
        self.cpu = None
        self.filetype = None
        self.dylibs = []
        self.minimum_macos = None
        self.exports = []
        self.signature = None  # (offset, size) relative to the slice
        self._read()

    def bytes(self):
        return self.data[self.offset:self.offset + self.size]

    def _read(self):
        d = self.data
        base = self.offset
        if self.size < 32:
            raise MachOError("a slice of %d bytes has no header" % self.size)
        magic, cputype, _sub, filetype, ncmds, sizeofcmds, _flags, _res = struct.unpack_from("<8I", d, base)
        if magic != MH_MAGIC_64:
            raise MachOError("slice magic %#x is not a 64-bit little-endian Mach-O" % magic)
        self.cpu = CPU_TYPES.get(cputype, "cputype %#x" % cputype)
        self.filetype = filetype
        if 32 + sizeofcmds > self.size:
            raise MachOError("load commands run past the slice")
        at = base + 32
        trie = None
        for _ in range(ncmds):
            cmd, cmdsize = struct.unpack_from("<2I", d, at)
            if cmdsize < 8 or at + cmdsize > base + 32 + sizeofcmds:
                raise MachOError("load command %#x has a bad size %d" % (cmd, cmdsize))
            if cmd in DYLIB_COMMANDS:
                (name_off,) = struct.unpack_from("<I", d, at + 8)
                raw = d[at + name_off:at + cmdsize]
                self.dylibs.append(raw.split(b"\0", 1)[0].decode("utf-8", "replace"))
            elif cmd == LC_CODE_SIGNATURE:
                self.signature = struct.unpack_from("<2I", d, at + 8)
            elif cmd in (LC_DYLD_INFO, LC_DYLD_INFO_ONLY):
                export_off, export_size = struct.unpack_from("<2I", d, at + 40)
                if export_size:
                    trie = (export_off, export_size)
            elif cmd == LC_DYLD_EXPORTS_TRIE:
                trie = struct.unpack_from("<2I", d, at + 8)
            elif cmd == LC_VERSION_MIN_MACOSX:
                (version,) = struct.unpack_from("<I", d, at + 8)
                self.minimum_macos = _version(version)
            elif cmd == LC_BUILD_VERSION:
                platform, minos = struct.unpack_from("<2I", d, at + 8)
                if platform == PLATFORM_MACOS:
                    self.minimum_macos = _version(minos)
            at += cmdsize
        if trie is not None:
            off, size = trie
            if off + size > self.size:
                raise MachOError("the export trie runs past the slice")
            self.exports = _trie_names(d[base + off:base + off + size])


def _version(packed):
    """xxxx.yy.zz nibbles, as (major, minor)."""
    return (packed >> 16, (packed >> 8) & 0xFF)


def _uleb(buf, at):
    value = shift = 0
    while True:
        if at >= len(buf):
            raise MachOError("a ULEB128 runs past the export trie")
        b = buf[at]
        at += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if not b & 0x80:
            return value, at


def _trie_names(trie):
    """Every name with export info in the trie (dyld's prefix tree)."""
    names = []
    stack = [(0, b"")]
    seen = set()
    while stack:
        node, prefix = stack.pop()
        if node in seen or node >= len(trie):
            raise MachOError("the export trie loops or points outside itself")
        seen.add(node)
        info_size, at = _uleb(trie, node)
        if info_size:
            names.append(prefix.decode("utf-8", "replace"))
        at += info_size
        if at >= len(trie):
            raise MachOError("an export trie node runs past the trie")
        children = trie[at]
        at += 1
        for _ in range(children):
            end = trie.index(b"\0", at)
            edge = trie[at:end]
            child, at = _uleb(trie, end + 1)
            stack.append((child, prefix + edge))
    return sorted(names)


def read(path):
    """The slices of a Mach-O file (one for a thin file)."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 8:
        raise MachOError("%s is %d bytes long" % (path, len(data)))
    (magic,) = struct.unpack_from(">I", data, 0)
    if magic in (FAT_MAGIC, FAT_MAGIC_64):
        (count,) = struct.unpack_from(">I", data, 4)
        slices = []
        for i in range(count):
            if magic == FAT_MAGIC:
                cpu, _sub, offset, size, _align = struct.unpack_from(">5I", data, 8 + 20 * i)
            else:
                cpu, _sub, offset, size, _align, _res = struct.unpack_from(">2I2Q2I", data, 8 + 32 * i)
            if offset + size > len(data):
                raise MachOError("slice %d runs past the file" % i)
            s = Slice(data, offset, size)
            if CPU_TYPES.get(cpu) != s.cpu:
                raise MachOError("slice %d is %s, its fat header says cputype %#x" % (i, s.cpu, cpu))
            slices.append(s)
        return slices
    return [Slice(data, 0, len(data))]
