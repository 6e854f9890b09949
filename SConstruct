# Builds the Dragimation GDExtension, its core tests and its fuzz targets.
#   scons                       the library for target=template_debug
#   scons target=template_release
#   scons platform=P arch=A toolchain=zig   a library for another platform
#                               (linux/windows x86_64/arm64, macos universal)
#   scons tests                 the GoogleTest binary for the core (ASan/UBSan)
#   scons platform=P arch=A toolchain=zig tests digest
#                               the core tests and the digest program for P.A,
#                               in build/cross/P.A/ (run under qemu or Wine)
#   scons digest                the digest program for this machine
#   scons fuzz                  libFuzzer targets (clang)
#   scons bench                 the core benchmark (optimised, no sanitizers)
#   scons smoke                 the binding's test library (tests/binding/smoke/bin)
# GODOT (environment) names the Godot whose gdextension_interface.h is dumped;
# ZIG the zig binary toolchain=zig compiles with; LIPO the llvm-lipo that
# joins the macOS slices; LLVM_STRIP the llvm-strip for zig's Linux libraries.
import os

import toolchains

vars = Variables()
vars.Add(EnumVariable("target", "build target", "template_debug", ("template_debug", "template_release")))
vars.Add(EnumVariable("platform", "target platform", "linux", ("linux", "windows", "macos")))
vars.Add(EnumVariable("arch", "target architecture", "x86_64", ("x86_64", "arm64", "universal")))
vars.Add(EnumVariable("toolchain", "compilers (see site_scons/toolchains.py)", "host", ("host", "zig")))
vars.Add(PathVariable("bin", "where the library goes", "addons/dragimation/bin", PathVariable.PathAccept))
# Warnings are errors everywhere, so a warning fails here as it fails in CI;
# werror=0 lets a developer build through one while working on it.
vars.Add(BoolVariable("werror", "treat warnings as errors", True))
env = Environment(variables=vars, ENV=os.environ)
# Build state lives with the build, not in the source tree.
SConsignFile("build/sconsign")
Help(vars.GenerateHelpText(env))
platform = env["platform"]
arch = env["arch"]
if (platform == "macos") != (arch == "universal"):
    print("dragimation: macos is built as one universal library (arch=universal), and only macos is")
    Exit(2)
# The slices a library is made of: one, or macOS's two joined by lipo.
slices = ["x86_64", "arm64"] if arch == "universal" else [arch]
try:
    for a in slices:
        toolchains.configure(env.Clone(), platform, a, env["toolchain"], os.environ.get("ZIG", ""))
except toolchains.ToolchainError as e:
    print("dragimation: %s" % e)
    Exit(2)
# The host's own tests, fuzz targets and benchmark are built only for the
# host; another platform's build asks for its library or its core tests.
native = platform == "linux" and arch == "x86_64" and env["toolchain"] == "host"

gen_dir = "build/gen"
godot = os.environ.get("GODOT", "godot")
header = env.Command(
    gen_dir + "/gdextension_interface.h",
    [],
    "cd %s && %s --headless --dump-gdextension-interface >/dev/null 2>&1" % (gen_dir, godot),
)
env.Precious(header)
env.NoClean(header)

# The engine methods the binding calls (gdextension/src/binding/engine.h),
# by class and name; their hashes come from the extension_api.json the same
# Godot dumps, so nothing of the engine's API is vendored.
ENGINE_METHODS = [
    ("Object", "get"),
    ("Animation", "get_track_count"),
    ("Animation", "track_get_type"),
    ("Animation", "track_set_key_transition"),
    ("Animation", "position_track_insert_key"),
    ("Animation", "rotation_track_insert_key"),
    ("Animation", "scale_track_insert_key"),
    ("Animation", "blend_shape_track_insert_key"),
    ("Animation", "track_get_key_count"),
    ("Animation", "track_get_key_time"),
    ("Animation", "track_get_key_transition"),
    ("Animation", "track_get_key_value"),
    ("Animation", "track_insert_key"),
    ("Animation", "track_remove_key"),
]
api_json = env.Command(
    gen_dir + "/extension_api.json",
    [],
    "cd %s && %s --headless --dump-extension-api >/dev/null 2>&1" % (gen_dir, godot),
)
env.Precious(api_json)
env.NoClean(api_json)


def engine_method_hashes(target, source, env):
    import json

    with open(str(source[0])) as f:
        classes = {c["name"]: c for c in json.load(f)["classes"]}
    with open(str(target[0]), "w") as out:
        out.write("// Generated from extension_api.json by SConstruct.\n")
        out.write("#pragma once\n#include <cstdint>\nnamespace gdx {\n")
        for cls, method in ENGINE_METHODS:
            found = [m for m in classes[cls].get("methods", []) if m["name"] == method]
            if not found:
                raise RuntimeError("extension_api.json has no %s.%s" % (cls, method))
            out.write("inline constexpr std::int64_t kHash_%s_%s = %d;\n" % (cls, method, found[0]["hash"]))
        out.write("}  // namespace gdx\n")


env["ENGINE_METHODS"] = ENGINE_METHODS
engine_header = env.Command(
    gen_dir + "/engine_methods.gen.h", api_json, env.Action(engine_method_hashes, varlist=["ENGINE_METHODS"])
)

warnings = ["-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wconversion", "-Wno-sign-conversion"]
if env["werror"]:
    warnings.append("-Werror")
env.Append(CXXFLAGS=["-std=c++17"] + warnings)

core_sources = Glob("gdextension/src/core/*.cpp", strings=True)


# The class reference XML, embedded so the editor's help can show it.
def embed_docs(target, source, env):
    with open(str(target[0]), "w") as out:
        out.write("// Generated from addons/dragimation/doc_classes by SConstruct.\n")
        out.write("#pragma once\n#include <cstddef>\nnamespace dragimation {\n")
        out.write("struct DocClass { const char *xml; std::size_t size; };\n")
        out.write("inline constexpr DocClass kDocClasses[] = {\n")
        for src in source:
            data = open(str(src), "rb").read()
            out.write('    {"%s", %d},\n' % ("".join("\\x%02x" % b for b in data), len(data)))
        out.write("};\n}  // namespace dragimation\n")


doc_header = env.Command(
    gen_dir + "/doc_classes.gen.h", sorted(Glob("addons/dragimation/doc_classes/*.xml", strings=True)), embed_docs
)

# The extension: no exceptions and no RTTI across the C boundary.
def library_env(slice_arch):
    e = env.Clone()
    toolchains.configure(e, platform, slice_arch, e["toolchain"], os.environ.get("ZIG", ""))
    e.Append(CPPPATH=[gen_dir])
    e.Append(CXXFLAGS=["-fno-exceptions", "-fno-rtti", "-fvisibility=hidden"])
    if platform != "windows":
        e.Append(CXXFLAGS=["-fPIC"])
    if e["target"] == "template_release":
        e.Append(CXXFLAGS=["-O2"], CPPDEFINES=["NDEBUG"])
    else:
        e.Append(CXXFLAGS=["-O2", "-g"])
    if e["toolchain"] == "host":
        # The C++ runtime is linked in, so the library needs nothing a
        # machine without a compiler lacks.
        e.Append(LINKFLAGS=["-static-libstdc++", "-static-libgcc", "-Wl,--no-undefined"])
        if platform == "windows":
            e.Append(LINKFLAGS=["-static"])
    elif platform == "macos":
        # zig's own linker, through build-lib: given entitlements it signs
        # every slice ad hoc (Apple Silicon runs no unsigned code; zig c++
        # signs only arm64). An empty set of entitlements asks for nothing.
        e["SHLINKCOM"] = (
            '"$ZIG" build-lib -dynamic -target $ZIG_TARGET -O ReleaseFast -lc++ --entitlements $ENTITLEMENTS '
            "-install_name @rpath/$INSTALL_NAME -femit-bin=$TARGET $SOURCES"
        )
    else:
        e.Append(LINKFLAGS=["-Wl,--no-undefined"])
    return e


entitlements = env.Textfile(
    gen_dir + "/no_entitlements.plist",
    [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<!DOCTYPE plist PUBLIC "-//Apple//DTD PLIST 1.0//EN" "http://www.apple.com/DTDs/PropertyList-1.0.dtd">',
        '<plist version="1.0">',
        "<dict/>",
        "</plist>",
    ],
)
lib_sources = core_sources + Glob("gdextension/src/binding/*.cpp", strings=True) + Glob("gdextension/src/classes/*.cpp", strings=True)
if env["toolchain"] == "zig" and platform == "linux":
    # What GCC's crtbeginS.o does for every library and zig's linker does not.
    lib_sources.append("gdextension/src/toolchain/zig_unload.cpp")
suffix = toolchains.SUFFIXES[platform]
lib_name = "%s/libdragimation.%s.%s.%s%s" % (env["bin"], platform, env["target"], arch, suffix)
slice_libs = []
for slice_arch in slices:
    lib_env = library_env(slice_arch)
    if env["toolchain"] == "host":
        lib_build = "build/obj/%s.%s/" % (platform, env["target"])
    else:
        lib_build = "build/obj/%s.%s.%s.zig/" % (platform, slice_arch, env["target"])
    lib_objs = []
    for src in lib_sources:
        obj = lib_env.SharedObject(lib_build + src.replace("/", "_").replace(".cpp", ""), src)
        lib_env.Depends(obj, [header, doc_header, engine_header])
        lib_objs.append(obj)
    out = lib_name if len(slices) == 1 else "%s%s%s" % (lib_build, "libdragimation", suffix)
    shlib = lib_env.SharedLibrary(
        out, lib_objs, SHLIBPREFIX="", SHLIBSUFFIX=suffix, ENTITLEMENTS=entitlements[0], INSTALL_NAME=os.path.basename(lib_name)
    )
    if platform == "macos":
        lib_env.Depends(shlib, entitlements)
    if env["toolchain"] == "zig" and platform == "linux" and env["target"] == "template_release":
        # zig links in its libc++ with debug information, ten times the
        # library's size; stripping afterwards keeps zig's cached libc++
        # the one the core tests link too (zig's -s would build another).
        lib_env.AddPostAction(shlib, '"%s" --strip-all $TARGET' % os.environ.get("LLVM_STRIP", "llvm-strip-14"))
    slice_libs.append(shlib)
if len(slices) == 1:
    library = slice_libs[0]
else:
    lipo = os.environ.get("LIPO", "llvm-lipo-14")
    library = env.Command(lib_name, slice_libs, '"%s" -create $SOURCES -output $TARGET' % lipo)
Default(library)
Alias("library", library)

# The binding's test library: the binding with DragimationSmoke and its own
# entry point instead of the product's classes. Linux only; never packaged.
if native:
    smoke_env = library_env("x86_64")
    smoke_env.Append(CPPPATH=["gdextension/src"])
    smoke_objs = [
        smoke_env.SharedObject("build/obj/smoke/" + src.replace("/", "_").replace(".cpp", ""), src)
        for src in Glob("gdextension/src/binding/*.cpp", strings=True) + Glob("gdextension/tests/binding/*.cpp", strings=True)
        if not src.endswith("/entry.cpp")
    ]
    for obj in smoke_objs:
        smoke_env.Depends(obj, [header, engine_header])
    smoke = smoke_env.SharedLibrary(
        "tests/binding/smoke/bin/libdragimation_smoke.linux.x86_64.so", smoke_objs, SHLIBPREFIX="", SHLIBSUFFIX=".so"
    )
    Alias("smoke", smoke)
else:
    Alias("smoke", [])

# The digest program (gdextension/tests/digest): the core's outputs on fixed
# inputs, to compare bit for bit across platforms.
digest_sources = core_sources + ["gdextension/tests/digest/core_digest.cpp"]

if native:
    # Core tests: the core alone, with sanitizers, against Debian's GoogleTest.
    test_env = env.Clone()
    test_env.Append(CPPPATH=["gdextension/src"])
    # Undefined behaviour must abort, or a failing test would print and go on.
    san = ["-fsanitize=address,undefined", "-fno-omit-frame-pointer", "-fno-sanitize-recover=all"]
    test_env.Append(CXXFLAGS=["-O1", "-g"] + san, LINKFLAGS=san, LIBS=["gtest", "gtest_main", "pthread"])
    test_objs = [
        test_env.Object("build/obj/tests/" + src.replace("/", "_").replace(".cpp", ""), src)
        for src in core_sources + Glob("gdextension/tests/*_test.cpp", strings=True)
    ]
    tests = test_env.Program("build/tests/core_tests", test_objs)
    Alias("tests", tests)
    digest_env = env.Clone()
    digest_env.Append(CPPPATH=["gdextension/src"], CXXFLAGS=["-O2"])
    digest = digest_env.Program(
        "build/tests/core_digest",
        [digest_env.Object("build/obj/digest/" + src.replace("/", "_").replace(".cpp", ""), src) for src in digest_sources],
    )
    Alias("digest", digest)
else:
    # Another platform's core tests and digest program, built as its library
    # is (same compiler, optimisation and floating-point flags), against
    # GoogleTest compiled from Debian's source package for that platform.
    if len(slices) == 1:
        cross_env = env.Clone()
        toolchains.configure(cross_env, platform, arch, env["toolchain"], os.environ.get("ZIG", ""))
        gtest_root = os.environ.get("GTEST_SOURCE", "/usr/src/googletest/googletest")
        cross_env.Append(CPPPATH=["gdextension/src", gtest_root + "/include", gtest_root], CXXFLAGS=["-O2"])
        if platform == "windows":
            # The tests use POSIX's M_PI, which Windows' math.h defines only
            # when asked.
            cross_env.Append(CPPDEFINES=["_USE_MATH_DEFINES"])
        if env["toolchain"] == "host":
            cross_env.Append(LINKFLAGS=["-static"])
        cross_build = "build/obj/cross/%s.%s.%s/" % (platform, arch, env["toolchain"])
        cross_dir = "build/cross/%s.%s/" % (platform, arch)
        exe = toolchains.PROGRAM_SUFFIXES[platform]

        def cross_objects(sources):
            return [cross_env.Object(cross_build + os.path.splitext(src)[0].replace("/", "_"), src) for src in sources]

        # GoogleTest is what runs the tests, not what they test: unoptimised,
        # it compiles in half the time.
        gtest_env = cross_env.Clone()
        gtest_env["CXXFLAGS"] = [f for f in gtest_env["CXXFLAGS"] if f != "-O2"] + ["-O0"]
        gtest_objs = [
            gtest_env.Object(cross_build + os.path.splitext(src)[0].replace("/", "_"), src)
            for src in [gtest_root + "/src/gtest-all.cc", gtest_root + "/src/gtest_main.cc"]
        ]
        cross_tests = cross_env.Program(
            cross_dir + "core_tests" + exe,
            cross_objects(core_sources + Glob("gdextension/tests/*_test.cpp", strings=True)) + gtest_objs,
        )
        cross_digest = cross_env.Program(cross_dir + "core_digest" + exe, cross_objects(digest_sources))
        Alias("tests", cross_tests)
        Alias("digest", cross_digest)
    else:
        Alias("tests", [])
        Alias("digest", [])

if native:
    # Fuzz targets: clang's libFuzzer with the same sanitizers.
    fuzz_env = env.Clone(CXX="clang++")
    fuzz_env.Append(CPPPATH=["gdextension/src"])
    fsan = ["-fsanitize=fuzzer,address,undefined", "-fno-omit-frame-pointer", "-fno-sanitize-recover=all"]
    fuzz_env.Append(CXXFLAGS=["-O1", "-g"] + fsan, LINKFLAGS=fsan)
    fuzzers = []
    for src in Glob("gdextension/tests/fuzz_*.cpp", strings=True):
        name = os.path.splitext(os.path.basename(src))[0]
        objs = [fuzz_env.Object("build/obj/fuzz/%s_%s" % (name, c.replace("/", "_").replace(".cpp", "")), c) for c in core_sources]
        objs.append(fuzz_env.Object("build/obj/fuzz/" + name, src))
        fuzzers.append(fuzz_env.Program("build/fuzz/" + name, objs))
    Alias("fuzz", fuzzers)

    # The core benchmark: what only a benchmark needs (the brute-force projector,
    # huge smoothing) stays out of the shipping library's bound classes.
    bench_env = env.Clone()
    bench_env.Append(CPPPATH=["gdextension/src"], CXXFLAGS=["-O2"], CPPDEFINES=["NDEBUG"])
    bench_objs = [
        bench_env.Object("build/obj/bench/" + src.replace("/", "_").replace(".cpp", ""), src)
        for src in core_sources + Glob("gdextension/bench/*.cpp", strings=True)
    ]
    bench = bench_env.Program("build/bench/core_bench", bench_objs)
    Alias("bench", bench)
else:
    Alias("fuzz", [])
    Alias("bench", [])
