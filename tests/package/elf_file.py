"""Reads what the package test checks in an ELF shared library: its class,
type and machine, the libraries it needs (DT_NEEDED), the symbols it exports
(defined, global or weak, default visibility, in .dynsym) and imports
(undefined there), and the symbol versions it needs from each library
(GLIBC_2.28...). Layouts from the System V
gABI and the LSB (version needs); 64-bit little-endian only."""
import struct

ELFCLASS64 = 2
ELFDATA2LSB = 1
ET_DYN = 3
MACHINES = {62: "x86_64", 183: "aarch64"}
SHT_DYNSYM = 11
SHT_DYNAMIC = 6
SHT_GNU_VERNEED = 0x6FFFFFFE
DT_NEEDED = 1
STB_GLOBAL = 1
STB_WEAK = 2
STV_DEFAULT = 0
SHN_UNDEF = 0


class ElfError(ValueError):
    """The bytes are not the ELF this reader understands."""


class ElfLibrary:
    """The facts of one ELF file."""

    def __init__(self, path):
        with open(path, "rb") as f:
            self.data = f.read()
        d = self.data
        if len(d) < 64 or d[:4] != b"\x7fELF":
            raise ElfError("%s is not an ELF file" % path)
        if d[4] != ELFCLASS64 or d[5] != ELFDATA2LSB:
            raise ElfError("%s is not 64-bit little-endian ELF (class %d, data %d)" % (path, d[4], d[5]))
        self.type, machine = struct.unpack_from("<HH", d, 16)
        self.machine = MACHINES.get(machine, "e_machine %d" % machine)
        shoff, = struct.unpack_from("<Q", d, 40)
        shentsize, shnum, _shstrndx = struct.unpack_from("<HHH", d, 58)
        if shoff + shnum * shentsize > len(d):
            raise ElfError("%s: section headers run past the file" % path)
        self.sections = [struct.unpack_from("<IIQQQQIIQQ", d, shoff + i * shentsize) for i in range(shnum)]
        self.needed = []
        self.exports = []
        self.imports = []
        self.version_needs = {}
        for sh in self.sections:
            kind = sh[1]
            if kind == SHT_DYNAMIC:
                self._read_dynamic(sh)
            elif kind == SHT_DYNSYM:
                self._read_dynsym(sh)
            elif kind == SHT_GNU_VERNEED:
                self._read_verneed(sh)

    def _strings(self, index):
        sh = self.sections[index]
        return self.data[sh[4]:sh[4] + sh[5]]

    @staticmethod
    def _name(table, at):
        return table[at:table.index(b"\0", at)].decode("utf-8", "replace")

    def _read_dynamic(self, sh):
        strings = self._strings(sh[6])
        for at in range(sh[4], sh[4] + sh[5], 16):
            tag, value = struct.unpack_from("<qQ", self.data, at)
            if tag == DT_NEEDED:
                self.needed.append(self._name(strings, value))

    def _read_dynsym(self, sh):
        strings = self._strings(sh[6])
        for at in range(sh[4], sh[4] + sh[5], 24):
            name, info, other, shndx = struct.unpack_from("<IBBH", self.data, at)
            bind = info >> 4
            if not name or bind not in (STB_GLOBAL, STB_WEAK):
                continue
            if shndx == SHN_UNDEF:
                self.imports.append(self._name(strings, name))
            elif other & 3 == STV_DEFAULT:
                self.exports.append(self._name(strings, name))

    def _read_verneed(self, sh):
        strings = self._strings(sh[6])
        at = sh[4]
        while True:
            _version, count, file_at, aux, nxt = struct.unpack_from("<HHIII", self.data, at)
            names = self.version_needs.setdefault(self._name(strings, file_at), [])
            entry = at + aux
            for _ in range(count):
                _hash, _flags, _other, name_at, aux_next = struct.unpack_from("<IHHII", self.data, entry)
                names.append(self._name(strings, name_at))
                if not aux_next:
                    break
                entry += aux_next
            if not nxt:
                break
            at += nxt


def glibc_floor(library):
    """The newest GLIBC_x.y version the library needs, as a tuple (0, 0) if none."""
    newest = (0, 0)
    for names in library.version_needs.values():
        for name in names:
            if name.startswith("GLIBC_") and name[6:].replace(".", "").isdigit():
                newest = max(newest, tuple(int(p) for p in name[6:].split(".")))
    return newest
