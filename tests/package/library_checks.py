"""What every library in the zip must be, for a machine that has never seen
a compiler: the format and architecture its platform loads, Godot's entry
symbol exported, only the system's own libraries linked (the C++ runtime
linked in), and on macOS an ad-hoc code signature the kernel accepts on
every slice. Each check raises AssertionError saying what is wrong."""
import re

import code_signature
import elf_file
import macho_file
import pe_file

ENTRY = "dragimation_library_init"
# The oldest glibc the Linux libraries may need (site_scons/toolchains.py).
GLIBC_FLOOR = (2, 28)
# The oldest macOS Godot 4.6 runs on, per architecture.
MACOS_FLOOR = {"x86_64": (10, 13), "arm64": (11, 0)}
ELF_MACHINES = {"x86_64": "x86_64", "arm64": "aarch64"}
# glibc's own parts; a C++ runtime (libstdc++, libc++, libgcc_s) is not one.
GLIBC_LIBRARIES = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1",
                   "ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}
# Windows' own DLLs and its C runtime's API sets; MinGW's libstdc++-6.dll,
# libgcc_s_seh-1.dll, libwinpthread-1.dll, LLVM's libc++.dll or the Visual
# C++ redistributable (vcruntime140.dll, msvcp140.dll) are not.
WINDOWS_DLLS = {"kernel32.dll", "user32.dll", "advapi32.dll", "ntdll.dll", "msvcrt.dll", "ucrtbase.dll",
                "bcrypt.dll", "ws2_32.dll", "shell32.dll", "ole32.dll"}
WINDOWS_API_SET = re.compile(r"^api-ms-win-[a-z0-9-]+\.dll$")
# What every Mac has: libSystem, the system's own libc++, frameworks.
MACOS_SYSTEM = re.compile(r"^(/usr/lib/[^/]+\.dylib|/System/Library/Frameworks/.+)$")


def check_elf(path, arch):
    lib = elf_file.ElfLibrary(path)
    assert lib.type == elf_file.ET_DYN, "e_type %d is not a shared object" % lib.type
    assert lib.machine == ELF_MACHINES[arch], "machine is %s, not %s" % (lib.machine, ELF_MACHINES[arch])
    assert ENTRY in lib.exports, "%s is not exported (exports: %s)" % (ENTRY, lib.exports[:10])
    others = sorted(set(lib.needed) - GLIBC_LIBRARIES)
    assert not others, "needs libraries a system may lack: %s" % others
    # Destructors registered with __cxa_atexit must be run when Godot
    # unloads the library (gdextension/src/toolchain/zig_unload.cpp), or they run
    # at exit, into unmapped code.
    if "__cxa_atexit" in lib.imports:
        assert "__cxa_finalize" in lib.imports, "registers destructors but never runs them on unload"
    floor = elf_file.glibc_floor(lib)
    assert floor <= GLIBC_FLOOR, "needs glibc %d.%d, newer than %d.%d: %s" % (
        floor + GLIBC_FLOOR + ({k: v for k, v in lib.version_needs.items()},))


def check_pe(path, arch):
    lib = pe_file.PeLibrary(path)
    assert lib.is_dll, "not a DLL (characteristics %#x)" % lib.characteristics
    assert lib.machine == arch, "machine is %s, not %s" % (lib.machine, arch)
    assert ENTRY in lib.exports, "%s is not exported (exports: %s)" % (ENTRY, lib.exports[:10])
    others = sorted(d for d in lib.imports if d.lower() not in WINDOWS_DLLS and not WINDOWS_API_SET.match(d.lower()))
    assert not others, "imports DLLs Windows does not have: %s" % others


def check_macho(path, archs):
    slices = macho_file.read(path)
    got = sorted(s.cpu for s in slices)
    assert got == sorted(archs), "slices are %s, not %s" % (got, sorted(archs))
    for s in slices:
        assert s.filetype == macho_file.MH_DYLIB, "%s: file type %d is not a dylib" % (s.cpu, s.filetype)
        assert "_" + ENTRY in s.exports, "%s: _%s is not in the export trie (%s)" % (s.cpu, ENTRY, s.exports[:10])
        others = [d for d in s.dylibs if not MACOS_SYSTEM.match(d)]
        assert not others, "%s: links dylibs outside the system: %s" % (s.cpu, others)
        assert s.minimum_macos is not None, "%s: no minimum macOS version" % s.cpu
        assert s.minimum_macos <= MACOS_FLOOR[s.cpu], "%s: needs macOS %d.%d, newer than Godot's %d.%d" % (
            (s.cpu,) + s.minimum_macos + MACOS_FLOOR[s.cpu])
        try:
            directories = code_signature.verify(s.bytes(), s.signature)
        except code_signature.SignatureError as e:
            raise AssertionError("%s: %s" % (s.cpu, e))
        assert all(cd.adhoc for cd in directories), "%s: not an ad-hoc signature" % s.cpu
