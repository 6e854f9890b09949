#!/usr/bin/env python3
"""The addon's layout rules, read from its source: which folder may use
which (from every preload, load, extends and class_name reference), no
cycle of preloads, the runtime folders free of the editor API, the demo free
of the editor and the command line, and every file holding a class_name
named for it. Closes with "N passed, N failed"."""
import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import test_checks  # noqa: E402  (a sibling tool, found through the path above)

ADDON = "addons/dragimation/"
# Bottom up: a folder may use its own files and those of the layers below it.
RUNTIME_LAYERS = ["common", "path", "retime", "kept_timing", "view", "techniques"]
FRONT_ENDS = ["editor", "cli"]
# Techniques share their base folder; one technique never uses another.
TECHNIQUES = ["drag", "scrub", "sketch"]
RES_PATH = re.compile(r'res://([A-Za-z0-9_/.\-]+\.gd)')
CLASS_NAME = re.compile(r"^class_name\s+(\w+)", re.M)
EDITOR_API = re.compile(
    r"\b(EditorInterface|EditorPlugin|EditorUndoRedoManager|EditorSettings|EditorDock|"
    r"EditorFileSystem|EditorSelection|EditorInspector|EditorScript)\b"
)


def strip_comments(text):
    """The code of a GDScript file without its comments (strings kept)."""
    out = []
    for line in text.splitlines():
        code, quote = [], None
        for ch in line:
            if quote:
                code.append(ch)
                if ch == quote:
                    quote = None
            elif ch in "\"'":
                quote = ch
                code.append(ch)
            elif ch == "#":
                break
            else:
                code.append(ch)
        out.append("".join(code))
    return "\n".join(out)


def sources():
    """Every .gd file of the repository (path relative to it) with its code."""
    found = {}
    for top in ["addons", "demo"]:
        for root, _dirs, files in os.walk(os.path.join(REPO, top)):
            for name in files:
                if name.endswith(".gd"):
                    path = os.path.relpath(os.path.join(root, name), REPO)
                    with open(os.path.join(REPO, path), encoding="utf-8") as f:
                        found[path] = strip_comments(f.read())
    return found


def unit(path):
    """The layout unit a file belongs to: ("runtime", layer, technique or None),
    ("front", name), ("top", "plugin"), or None outside the product."""
    if path.startswith("demo/"):
        return ("front", "demo")
    if not path.startswith(ADDON):
        return None
    rest = path[len(ADDON):].split("/")
    if len(rest) == 1:
        return ("top", rest[0])
    if rest[0] in RUNTIME_LAYERS:
        tech = rest[1] if rest[0] == "techniques" and len(rest) > 2 else None
        return ("runtime", rest[0], tech)
    if rest[0] in FRONT_ENDS:
        return ("front", rest[0])
    return ("other", rest[0])


def dependencies(files):
    """For every file, the product files it uses (by path and by class_name)."""
    classes = {}
    for path, code in files.items():
        for name in CLASS_NAME.findall(code):
            classes[name] = path
    deps = {}
    for path, code in files.items():
        used = set()
        for target in RES_PATH.findall(code):
            if target in files:
                used.add(target)
        for name, where in classes.items():
            if where != path and re.search(r"\b%s\b" % name, code):
                used.add(where)
        deps[path] = used
    return deps, classes


def allowed(src, dst):
    """Whether file src may use file dst; the reason when not."""
    a, b = unit(src), unit(dst)
    if b is None or a is None:
        return True, ""
    if a[0] == "top":
        return True, ""
    if b[0] == "top":
        return False, "%s uses the plugin's entry file %s" % (src, dst)
    if a[0] == "front":
        if b[0] == "front" and b[1] != a[1]:
            return False, "front end %s uses another front end (%s)" % (src, dst)
        return True, ""
    if a[0] == "runtime":
        if b[0] != "runtime":
            return False, "runtime file %s uses %s" % (src, dst)
        la, lb = RUNTIME_LAYERS.index(a[1]), RUNTIME_LAYERS.index(b[1])
        if lb > la:
            return False, "%s (%s) uses %s, a layer above it (%s)" % (src, a[1], dst, b[1])
        if lb == la and a[1] == "techniques":
            if b[2] is not None and b[2] != a[2]:
                return False, "%s uses another technique's file %s" % (src, dst)
        return True, ""
    return False, "%s is in no known folder" % src


def snake(name):
    return re.sub(r"(?<=[a-z0-9])([A-Z])", r"_\1", name).lower()


def main():
    c = test_checks.Checks("layout")
    files = sources()
    deps, classes = dependencies(files)

    def the_sources_are_found():
        assert len([p for p in files if p.startswith(ADDON)]) > 40, "too few addon scripts: %d" % len(files)
        assert any(deps.values()), "no dependency was found at all"

    def every_file_is_in_a_known_folder():
        stray = [p for p in files if unit(p) and unit(p)[0] == "other"]
        assert not stray, "in no folder of the layout: %s" % stray

    def no_file_uses_a_layer_above_or_beside_it():
        wrong = []
        for src in sorted(deps):
            for dst in sorted(deps[src]):
                ok, why = allowed(src, dst)
                if not ok:
                    wrong.append(why)
        assert not wrong, "\n".join(wrong)

    def no_cycle_of_preloads():
        # Tarjan's strongly connected components over the preload graph.
        index, low, stack, on, cycles, counter = {}, {}, [], set(), [], [0]

        def visit(v):
            index[v] = low[v] = counter[0]
            counter[0] += 1
            stack.append(v)
            on.add(v)
            for w in deps[v]:
                if w not in index:
                    visit(w)
                    low[v] = min(low[v], low[w])
                elif w in on:
                    low[v] = min(low[v], index[w])
            if low[v] == index[v]:
                group = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    group.append(w)
                    if w == v:
                        break
                if len(group) > 1:
                    cycles.append(sorted(group))

        sys.setrecursionlimit(10000)
        for v in sorted(deps):
            if v not in index:
                visit(v)
        assert not cycles, "files that use each other in a cycle: %s" % cycles

    def the_runtime_uses_no_editor_api():
        wrong = [p for p, code in files.items()
                 if unit(p) and unit(p)[0] == "runtime" and EDITOR_API.search(code)]
        assert not wrong, "the editor API in runtime files: %s" % sorted(wrong)

    def the_demo_uses_no_front_end_of_the_addon():
        wrong = ["%s uses %s" % (p, d) for p in files if p.startswith("demo/")
                 for d in deps[p] if unit(d) and unit(d)[0] == "front" and unit(d)[1] != "demo"]
        assert not wrong, "\n".join(wrong)

    def files_are_named_for_their_class():
        wrong = ["%s holds %s (name it %s.gd)" % (path, name, snake(name))
                 for name, path in classes.items() if os.path.basename(path) != snake(name) + ".gd"]
        assert not wrong, "\n".join(wrong)

    for name, fn in [
        ("the_sources_are_found", the_sources_are_found),
        ("every_file_is_in_a_known_folder", every_file_is_in_a_known_folder),
        ("no_file_uses_a_layer_above_or_beside_it", no_file_uses_a_layer_above_or_beside_it),
        ("no_cycle_of_preloads", no_cycle_of_preloads),
        ("the_runtime_uses_no_editor_api", the_runtime_uses_no_editor_api),
        ("the_demo_uses_no_front_end_of_the_addon", the_demo_uses_no_front_end_of_the_addon),
        ("files_are_named_for_their_class", files_are_named_for_their_class),
    ]:
        c.case(name, fn)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
