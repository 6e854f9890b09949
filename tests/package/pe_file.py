"""Reads what the package test checks in a Windows DLL: its machine, whether
it is a DLL, the names it exports and the DLLs it imports. Layouts from
Microsoft's PE/COFF specification (PE32+ only)."""
import struct

MACHINES = {0x8664: "x86_64", 0xAA64: "arm64"}
IMAGE_FILE_DLL = 0x2000
PE32_PLUS = 0x20B


class PeError(ValueError):
    """The bytes are not the PE32+ image this reader understands."""


class PeLibrary:
    """The facts of one PE32+ file."""

    def __init__(self, path):
        with open(path, "rb") as f:
            self.data = f.read()
        d = self.data
        if len(d) < 64 or d[:2] != b"MZ":
            raise PeError("%s has no MZ header" % path)
        (pe,) = struct.unpack_from("<I", d, 0x3C)
        if d[pe:pe + 4] != b"PE\0\0":
            raise PeError("%s has no PE signature" % path)
        machine, nsections, _time, _sym, _nsym, opt_size, self.characteristics = struct.unpack_from("<HHIIIHH", d, pe + 4)
        self.machine = MACHINES.get(machine, "machine %#x" % machine)
        opt = pe + 24
        (magic,) = struct.unpack_from("<H", d, opt)
        if magic != PE32_PLUS:
            raise PeError("%s is not PE32+ (optional header magic %#x)" % (path, magic))
        (ndirs,) = struct.unpack_from("<I", d, opt + 108)
        dirs = [struct.unpack_from("<II", d, opt + 112 + 8 * i) for i in range(min(ndirs, 16))]
        table = opt + opt_size
        self.sections = [struct.unpack_from("<8sIIII", d, table + 40 * i) for i in range(nsections)]
        self.exports = self._exports(dirs[0]) if dirs and dirs[0][1] else []
        self.imports = self._imports(dirs[1]) if len(dirs) > 1 and dirs[1][1] else []

    @property
    def is_dll(self):
        return bool(self.characteristics & IMAGE_FILE_DLL)

    def _offset(self, rva):
        for _name, vsize, vaddr, rawsize, rawptr in self.sections:
            if vaddr <= rva < vaddr + max(vsize, rawsize):
                return rva - vaddr + rawptr
        raise PeError("RVA %#x lies in no section" % rva)

    def _string(self, rva):
        at = self._offset(rva)
        return self.data[at:self.data.index(b"\0", at)].decode("ascii", "replace")

    def _exports(self, directory):
        at = self._offset(directory[0])
        count, = struct.unpack_from("<I", self.data, at + 24)
        names_rva, = struct.unpack_from("<I", self.data, at + 32)
        names = self._offset(names_rva) if count else 0
        return [self._string(struct.unpack_from("<I", self.data, names + 4 * i)[0]) for i in range(count)]

    def _imports(self, directory):
        at = self._offset(directory[0])
        dlls = []
        while True:
            lookup, _time, _chain, name_rva, thunks = struct.unpack_from("<5I", self.data, at)
            if not (lookup or name_rva or thunks):
                return dlls
            dlls.append(self._string(name_rva))
            at += 20
