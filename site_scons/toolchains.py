"""The compilers each (platform, arch) of the library is built with.

host: this machine's g++ for linux.x86_64 (the development build and the
sanitizer tests) and Debian's MinGW-w64 for windows.x86_64.
zig: Zig's clang (`zig c++`, ZIG in the environment) for every platform the
package ships, from one pinned compiler: it brings the C libraries of each
target (an old glibc, MinGW's CRT, macOS's libSystem stubs) and builds its
libc++ for each, linked in statically, so a library needs nothing its system
lacks."""

# Zig target triples. Linux names the oldest glibc the library may need
# (2.28: Debian 10, Ubuntu 20.04, RHEL 8), so a library built on a newer
# machine still loads on those; macOS names the oldest macOS Godot 4.6
# runs on for each architecture.
ZIG_TARGETS = {
    ("linux", "x86_64"): "x86_64-linux-gnu.2.28",
    ("linux", "arm64"): "aarch64-linux-gnu.2.28",
    ("windows", "x86_64"): "x86_64-windows-gnu",
    ("windows", "arm64"): "aarch64-windows-gnu",
    ("macos", "x86_64"): "x86_64-macos.10.13",
    ("macos", "arm64"): "aarch64-macos.11.0",
}
SUFFIXES = {"linux": ".so", "windows": ".dll", "macos": ".dylib"}
PROGRAM_SUFFIXES = {"linux": "", "windows": ".exe", "macos": ""}


class ToolchainError(Exception):
    """A platform, arch and toolchain that do not go together."""


def configure(env, platform, arch, toolchain, zig):
    """Sets the compilers and the platform's own flags on env."""
    if toolchain == "host":
        if arch != "x86_64" or platform == "macos":
            raise ToolchainError("%s.%s is built with toolchain=zig (the host compilers build linux and windows x86_64)"
                                 % (platform, arch))
        if platform == "windows":
            # The POSIX-threads MinGW: GoogleTest, built with the library's
            # compiler for the Wine run, needs std::mutex, which the win32
            # one lacks.
            env.Replace(CXX="x86_64-w64-mingw32-g++-posix", CC="x86_64-w64-mingw32-gcc-posix",
                        LINK="x86_64-w64-mingw32-g++-posix", SHLINK="x86_64-w64-mingw32-g++-posix")
        return
    if not zig:
        raise ToolchainError("toolchain=zig needs ZIG (the zig binary) in the environment; tools/dev sets it")
    target = ZIG_TARGETS[(platform, arch)]
    compiler = '"%s" c++ -target %s' % (zig, target)
    env.Replace(CXX=compiler, CC='"%s" cc -target %s' % (zig, target), LINK=compiler, SHLINK=compiler)
    env.Replace(AR='"%s" ar' % zig, RANLIB='"%s" ranlib' % zig)
    # No fused multiply-add: clang fuses a * b + c wherever the target has
    # FMA (every arm64), which rounds once instead of twice, so the same core
    # would give other bits on arm64 than on x86_64 (GCC for the host's
    # baseline x86_64 has no FMA to fuse into).
    env.Append(CXXFLAGS=["-ffp-contract=off"])
    env["ZIG"] = zig
    env["ZIG_TARGET"] = target
    # zig tells objects from sources by their name: an .os is not an object.
    env["SHOBJSUFFIX"] = ".o"
    # Zig writes its cache to the working directory unless told otherwise.
    env["ENV"].setdefault("ZIG_GLOBAL_CACHE_DIR", env["ENV"].get("ZIG_LOCAL_CACHE_DIR", "build/zig-cache"))
    env["ENV"].setdefault("ZIG_LOCAL_CACHE_DIR", env["ENV"]["ZIG_GLOBAL_CACHE_DIR"])
