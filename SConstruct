# Builds the Dragimation GDExtension, its core tests and its fuzz targets.
#   scons                       the library for target=template_debug
#   scons target=template_release
#   scons tests                 the GoogleTest binary for the core (ASan/UBSan)
#   scons fuzz                  libFuzzer targets (clang)
#   scons bench                 the core benchmark (optimised, no sanitizers)
#   scons smoke                 the binding's test library (tests/binding/smoke/bin)
# GODOT (environment) names the Godot whose gdextension_interface.h is dumped.
import os

vars = Variables()
vars.Add(EnumVariable("target", "build target", "template_debug", ("template_debug", "template_release")))
vars.Add(EnumVariable("platform", "target platform", "linux", ("linux", "windows")))
# Warnings are errors everywhere, so a warning fails here as it fails in CI;
# werror=0 lets a developer build through one while working on it.
vars.Add(BoolVariable("werror", "treat warnings as errors", True))
env = Environment(variables=vars, ENV=os.environ)
# Build state lives with the build, not in the source tree.
SConsignFile("build/sconsign")
Help(vars.GenerateHelpText(env))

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
lib_env = env.Clone()
if env["platform"] == "windows":
    # Cross-compiled with Debian's MinGW-w64; the C++ runtime is linked in so
    # the DLL needs nothing a Windows machine lacks.
    lib_env.Replace(CXX="x86_64-w64-mingw32-g++", CC="x86_64-w64-mingw32-gcc", SHLINK="x86_64-w64-mingw32-g++")
    lib_env.Replace(SHLIBSUFFIX=".dll")
lib_env.Append(CPPPATH=[gen_dir])
lib_env.Append(CXXFLAGS=["-fno-exceptions", "-fno-rtti", "-fvisibility=hidden"])
if env["platform"] == "linux":
    lib_env.Append(CXXFLAGS=["-fPIC"])
if env["target"] == "template_release":
    lib_env.Append(CXXFLAGS=["-O2"], CPPDEFINES=["NDEBUG"])
else:
    lib_env.Append(CXXFLAGS=["-O2", "-g"])
if env["platform"] == "windows":
    lib_env.Append(LINKFLAGS=["-static", "-static-libstdc++", "-static-libgcc", "-Wl,--no-undefined"])
else:
    lib_env.Append(LINKFLAGS=["-static-libstdc++", "-static-libgcc", "-Wl,--no-undefined"])
lib_build = "build/obj/%s.%s/" % (env["platform"], env["target"])
lib_objs = []
for src in core_sources + Glob("gdextension/src/binding/*.cpp", strings=True) + Glob("gdextension/src/classes/*.cpp", strings=True):
    obj = lib_env.SharedObject(lib_build + src.replace("/", "_").replace(".cpp", ""), src)
    lib_env.Depends(obj, [header, doc_header, engine_header])
    lib_objs.append(obj)
library = lib_env.SharedLibrary(
    "addons/dragimation/bin/libdragimation.%s.%s.x86_64%s"
    % (env["platform"], env["target"], ".dll" if env["platform"] == "windows" else ".so"),
    lib_objs,
    SHLIBPREFIX="",
    SHLIBSUFFIX=".dll" if env["platform"] == "windows" else ".so",
)
Default(library)
Alias("library", library)

# The binding's test library: the binding with DragimationSmoke and its own
# entry point instead of the product's classes. Linux only; never packaged.
if env["platform"] == "linux":
    smoke_env = lib_env.Clone()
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
