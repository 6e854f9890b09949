"""Which library of a .gdextension Godot 4.6 picks, written the way Godot
picks it, and the feature tags it asks about on each platform.

Godot (core/extension/gdextension_library_loader.cpp,
find_extension_library) splits every key of [libraries] at the dots; a key
matches when every part is a feature the running Godot has; of the matching
keys the one with the most parts wins, the first such in the file on a tie.
The editor and an exported game ask OS::has_feature (core/os/os.cpp and the
platform's own tags); an export asks the export's features once per
architecture of the preset (editor/export/gdextension_export_plugin.h), with
the other architectures taken out."""
import configparser

# Godot 4.6's desktop editors: (OS tag, architecture tag). A build of its
# editor exists for each of these.
EDITOR_PLATFORMS = [
    ("linux", "x86_64"), ("linux", "arm64"), ("linux", "x86_32"), ("linux", "arm32"),
    ("windows", "x86_64"), ("windows", "arm64"), ("windows", "x86_32"),
    ("macos", "x86_64"), ("macos", "arm64"),
]
# What an export may name as binary_format/architecture per OS.
EXPORT_ARCHITECTURES = {
    "linux": ["x86_64", "arm64", "x86_32", "arm32"],
    "windows": ["x86_64", "arm64", "x86_32"],
    "macos": ["universal", "x86_64", "arm64"],
}
ALL_ARCHITECTURES = {"x86_32", "x86_64", "arm32", "arm64", "rv64", "ppc64", "wasm32", "loongarch64", "universal"}


def read_libraries(path):
    """The [libraries] keys and values of a .gdextension, in file order."""
    config = configparser.ConfigParser(interpolation=None, delimiters=("=",))
    config.optionxform = str  # tags are case-sensitive, as in Godot
    with open(path, encoding="utf-8") as f:
        config.read_file(f)
    return [(key, value.strip().strip('"')) for key, value in config.items("libraries")]


def pick(libraries, has_feature):
    """Godot's choice among (key, path) pairs, or None: (key, path)."""
    best = None
    best_tags = 0
    for key, path in libraries:
        tags = [t.strip() for t in key.split(".")]
        if all(has_feature(t) for t in tags) and len(tags) > best_tags:
            best, best_tags = (key, path), len(tags)
    return best


# The Godots that load an addon's library: the editor, the game the editor
# runs (its Play button: the editor binary again), an exported game.
BUILDS = ["editor", "editor_run", "template_debug", "template_release"]


def running_features(os_tag, arch, build, precision="single"):
    """OS::has_feature of a Godot of `build` (one of BUILDS) on os_tag/arch,
    built for `precision` ("single" or "double") floats."""
    tags = {os_tag, arch, "pc", "64" if arch in ("x86_64", "arm64") else "32", precision, "threads"}
    tags.add("x86" if arch.startswith("x86") else "arm")
    if os_tag == "linux":
        tags.add("linuxbsd")
    if os_tag == "macos":
        tags.add("universal")
    tags |= {
        "editor": {"editor", "debug", "editor_hint"},
        "editor_run": {"editor", "debug", "editor_runtime"},
        "template_debug": {"template", "debug", "template_debug"},
        "template_release": {"template", "release", "template_release"},
    }[build]
    return tags


def export_features(os_tag, preset_arch, debug):
    """The features an export of os_tag with binary_format/architecture
    preset_arch hands the GDExtension export plugin."""
    tags = {"pc", os_tag, preset_arch, "template", "single"}
    tags |= {"debug", "template_debug"} if debug else {"release", "template_release"}
    if os_tag == "macos" and preset_arch == "universal":
        tags |= {"x86_64", "arm64"}
    return tags


def exported(libraries, os_tag, preset_arch, debug):
    """What the export plugin copies into an export: {architecture: (key,
    path)} for each architecture of the preset it finds one for (a
    universal library counts for every architecture), and the architectures
    it would warn about finding none for."""
    features = export_features(os_tag, preset_arch, debug)
    archs = [t for t in sorted(features, key=lambda t: (t != "universal", t)) if t in ALL_ARCHITECTURES]
    rest = features - ALL_ARCHITECTURES
    found = {}
    added = set()
    for arch in archs:
        chosen = pick(libraries, lambda t, a=arch: t in rest or t == a)
        if chosen is None or chosen[1] in added:
            continue
        added.add(chosen[1])
        for each in ([a for a in archs if a != "universal"] if arch == "universal" else [arch]):
            found.setdefault(each, chosen)
    missing = [a for a in archs if a != "universal" and a not in found]
    return found, missing
