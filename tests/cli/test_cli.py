#!/usr/bin/env python3
"""Tests of the command line (tools/dev inspect|retime|path) from outside.

Builds a throwaway Godot project with the addon and copies of the test
scenes and of every asset in ../shared/data, then runs the real commands.
Prints a line per test and closes with "N passed, N failed".
"""
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEV = os.path.join(REPO, "tools", "dev")
# The shared data sits beside the repository (../shared/data), as on the
# developers' machines and in CI; DRAGIMATION_SHARED_DATA may point elsewhere.
SHARED = os.environ.get("DRAGIMATION_SHARED_DATA", os.path.join(os.path.dirname(REPO), "shared", "data"))
GODOT = os.environ["GODOT"]
sys.path.insert(0, os.path.join(REPO, "tools"))
import asset_project  # noqa: E402  (a sibling tool, found through the path above)
import test_checks  # noqa: E402


def run(*args):
    """Runs tools/dev with args; returns (exit code, stdout, stderr lines)."""
    p = subprocess.run([DEV, *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, [line for line in p.stderr.splitlines() if line.strip()]


def tree_hashes(root):
    out = {}
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d != ".godot"]
        for name in files:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                out[os.path.relpath(path, root)] = hashlib.sha256(f.read()).hexdigest()
    return out


COMPRESSED_SCRIPT = """extends SceneTree

func _initialize() -> void:
	var a := Animation.new()
	a.resource_name = "packed"
	a.length = 1.0
	var t := a.add_track(Animation.TYPE_POSITION_3D)
	a.track_set_path(t, "Node")
	a.position_track_insert_key(t, 0.0, Vector3.ZERO)
	a.position_track_insert_key(t, 1.0, Vector3.ONE)
	a.compress()
	ResourceSaver.save(a, "res://scenes/compressed.tres")
	quit()
"""


def make_project():
    root = tempfile.mkdtemp(prefix="dragimation-cli-")
    asset_project.make(root, ["tests/editor/scenes"])
    shutil.copytree(os.path.join(root, "tests", "editor", "scenes"), os.path.join(root, "scenes"))
    # An animation with a compressed track, as an import with compression makes.
    with open(os.path.join(root, "make_compressed.gd"), "w") as f:
        f.write(COMPRESSED_SCRIPT)
    subprocess.run([GODOT, "--headless", "--path", root, "-s", "res://make_compressed.gd"], capture_output=True,
                   timeout=120)
    return root


def write_map(root, name, source, playback, **extra):
    data = {"format": "dragimation-time-map", "version": 1, "source": source, "playback": playback}
    data.update(extra)
    path = os.path.join(root, name)
    with open(path, "w") as f:
        json.dump(data, f)
    return path


class Checks(test_checks.Checks):
    """Cases that run the command line in one throwaway project."""

    def __init__(self, project):
        super().__init__("cli")
        self.project = project

    def cli(self, *args):
        return run(*args, "--project", self.project)


def assets(project):
    """Every scene or imported file under data/ that holds animations."""
    found = []
    for folder, _, files in os.walk(os.path.join(project, "data")):
        for name in sorted(files):
            if name.endswith((".glb", ".gltf", ".tscn")):
                found.append(os.path.relpath(os.path.join(folder, name), project))
    return sorted(found)


def sections(data):
    """The file's sections: the text from one line starting with "[" to the next."""
    out, current = [], []
    for line in data.decode().split("\n"):
        if line.startswith("[") and current:
            out.append(current)
            current = []
        current.append(line)
    out.append(current)
    return out


def without_timing(lines):
    """The section's lines less its metadata/dragimation_timing property
    (its value may span lines, up to the next property or a blank line)."""
    out, inside = [], False
    for line in lines:
        if line.startswith("metadata/dragimation_timing = "):
            inside = True
            continue
        if inside and (line == "" or re.match(r"^[A-Za-z0-9_/]+ = ", line)):
            inside = False
        if not inside:
            out.append(line)
    return out


def outside_changes(before, after, name):
    """What changed in after besides the Animation called name's key times,
    Bezier points and length."""
    old, new = sections(before), sections(after)
    if len(old) != len(new):
        return ["%d sections became %d" % (len(old), len(new))]
    problems, changed = [], []
    for a, b in zip(old, new):
        if a == b:
            continue
        if not a[0].startswith('[sub_resource type="Animation"') or ('resource_name = "%s"' % name not in a
                                                                      and any(x.startswith("resource_name") for x in a)):
            problems.append("section %s changed" % a[0])
            continue
        changed.append(a[0])
        # The saver leaves out the default length (1.0): a retime may add the line.
        a = [x for x in a if not x.startswith("length = ")]
        b = [y for y in b if not y.startswith("length = ")]
        # A retime records itself in the Animation's kept timing (one property).
        a, b = without_timing(a), without_timing(b)
        for x, y in zip(a, b):
            if x != y and not (x.split(" ")[0] == y.split(" ")[0] and x.startswith(('"times": ', '"points": '))):
                problems.append("%s: %r became %r" % (a[0], x, y))
        if len(a) != len(b):
            problems.append("%s: %d lines became %d" % (a[0], len(a), len(b)))
    if len(changed) != 1:
        problems.append("%d Animation sections changed: %s" % (len(changed), changed))
    return problems


def main():
    project = make_project()
    c = Checks(project)
    ball = os.path.join(project, "scenes", "ball_2d.tscn")

    def identity_round_trip():
        code, first, err = c.cli("inspect", ball)
        assert code == 0, err
        identity = write_map(project, "identity.json", [0.0, 2.0], [0.0, 2.0])
        with open(ball, "rb") as f:
            original = f.read()
        code, out, err = c.cli("retime", ball, "--animation", "hop", "--timemap", identity)
        assert code == 0, err
        with open(ball, "rb") as f:
            assert f.read() == original, "an identity retime changed the file"
        assert not os.path.exists(ball + ".bak"), "a retime that changes nothing needs no backup"
        code, second, err = c.cli("inspect", ball)
        assert code == 0, err
        assert first == second, "inspect after an identity retime differs:\n%s\n%s" % (first, second)

    def known_map():
        target = os.path.join(project, "scenes", "known.tscn")
        m = write_map(project, "known.json", [0.0, 1.0, 2.0], [0.0, 2.0, 2.5])
        code, out, err = c.cli("retime", ball, "--animation", "hop", "--timemap", m, "--out", target)
        assert code == 0, err
        code, out, err = c.cli("inspect", target, "--animation", "hop")
        assert code == 0, err
        anim = json.loads(out)["animations"][0]
        assert anim["tracks"][0]["times"] == [0.0, 1.0, 2.0, 2.25, 2.5], anim["tracks"][0]["times"]
        assert anim["length"] == 2.5, anim["length"]

    def stable_json():
        code, out, err = c.cli("inspect", ball)
        assert code == 0, err
        data = json.loads(out)
        assert json.dumps(data, sort_keys=True, separators=(",", ":")) == out.strip(), "keys sorted, compact"
        track = data["animations"][0]["tracks"][0]
        assert set(track) == {"path", "type", "interpolation", "times", "transitions"}, track.keys()

    def bad_inputs():
        good = write_map(project, "good.json", [0.0, 2.0], [0.0, 3.0])
        broken = os.path.join(project, "broken.json")
        with open(broken, "w") as f:
            f.write("{not json")
        backwards = write_map(project, "backwards.json", [0.0, 2.0, 1.0], [0.0, 1.0, 2.0])
        flat = write_map(project, "flat.json", [0.0, 2.0], [1.0, 1.0])
        wrong = write_map(project, "wrong.json", [0.0, 2.0], [0.0, 2.0], format="other")
        cases = [
            ("missing file", ["inspect", os.path.join(project, "nope.tscn")], "no such file"),
            ("no such player", ["inspect", ball, "--player", "Nobody"], "no AnimationPlayer"),
            ("no such animation", ["retime", ball, "--animation", "fly", "--timemap", good], "no animation"),
            ("no such node", ["path", ball, "--animation", "hop", "--feature", "Ghost"], "no node"),
            ("no such bone", ["path", ball, "--animation", "hop", "--feature", "Coin:arm"], "no bone"),
            ("malformed map", ["retime", ball, "--animation", "hop", "--timemap", broken], "not valid JSON"),
            ("decreasing map", ["retime", ball, "--animation", "hop", "--timemap", backwards], "decrease"),
            ("flat map", ["retime", ball, "--animation", "hop", "--timemap", flat], "strictly increase"),
            ("foreign map", ["retime", ball, "--animation", "hop", "--timemap", wrong], "format"),
            ("missing map", ["retime", ball, "--animation", "hop", "--timemap", broken + "x"], "does not exist"),
            ("no command", ["inspect"], "needs a FILE"),
            ("unknown option", ["inspect", ball, "--colour", "red"], "unknown option --colour"),
            ("option twice", ["retime", ball, "--animation", "hop", "--animation", "hop", "--timemap", good],
             "--animation is given twice"),
            ("another command's option", ["inspect", ball, "--timemap", good], "inspect does not take --timemap"),
            ("value forgotten", ["retime", ball, "--animation", "hop", "--timemap", good, "--out", "--force"],
             "--out needs a value"),
            ("compressed track", ["retime", os.path.join(project, "scenes", "compressed.tres"), "--animation",
                                  "packed", "--timemap", good], "is compressed"),
        ]
        assert os.path.exists(os.path.join(project, "scenes", "compressed.tres")), "the compressed clip was made"
        before = tree_hashes(project)
        problems = []
        for label, args, expected in cases:
            code, out, err = c.cli(*args)
            if code == 0:
                problems.append("%s: exit 0" % label)
            if len(err) != 1 or expected not in err[0]:
                problems.append("%s: stderr %r (wanted one line with %r)" % (label, err, expected))
        after = tree_hashes(project)
        if before != after:
            changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
            problems.append("files changed: %s" % changed)
        assert not problems, "\n".join(problems)

    def every_asset_inspects():
        files = assets(project)
        assert files, "no assets found under %s" % SHARED
        problems = []
        counts = {}
        for rel in files:
            code, out, err = c.cli("inspect", "res://" + rel)
            if code != 0:
                problems.append("%s: %s" % (rel, err))
                continue
            animations = json.loads(out)["animations"]
            counts[os.path.basename(rel)] = len(animations)
            if not animations:
                problems.append("%s: no animations listed" % rel)
        assert not problems, "\n".join(problems)
        print("    inspected %s" % counts)

    def every_asset_retimes():
        problems = []
        for rel in assets(project):
            code, out, err = c.cli("inspect", "res://" + rel)
            if code != 0:
                problems.append("%s: %s" % (rel, err))
                continue
            for anim in json.loads(out)["animations"]:
                if anim["name"].endswith("RESET"):
                    continue
                length = anim["length"]
                m = write_map(project, "half.json", [0.0, length], [0.0, length * 0.5])
                imported = not rel.endswith(".tscn")
                safe = anim["name"].replace("/", "_")
                out_file = os.path.join(project, "out_%s_%s.tres" % (os.path.basename(rel), safe))
                before = tree_hashes(os.path.join(project, "data"))
                args = ["retime", "res://" + rel, "--animation", anim["name"], "--timemap", m]
                if imported:
                    code, _, err = c.cli(*args)
                    if code == 0 or not any("read-only" in line for line in err):
                        problems.append("%s %s: an import must be refused without --out" % (rel, anim["name"]))
                    args += ["--out", out_file]
                else:
                    args += ["--out", os.path.join(project, "out_%s_%s.tscn" % (os.path.basename(rel), safe))]
                code, _, err = c.cli(*args)
                if code != 0:
                    problems.append("%s %s: %s" % (rel, anim["name"], err))
                    continue
                if imported and tree_hashes(os.path.join(project, "data")) != before:
                    problems.append("%s: the import changed" % rel)
                if imported:
                    code, out2, err = c.cli("inspect", out_file)
                    got = json.loads(out2)["animations"][0] if code == 0 else None
                    if got is None or abs(got["length"] - length * 0.5) > 1e-5:
                        problems.append("%s %s: retimed copy wrong: %s" % (rel, anim["name"], err or got["length"]))
                    else:
                        for old, new in zip(anim["tracks"], got["tracks"]):
                            if len(old["times"]) != len(new["times"]):
                                problems.append("%s %s: key count changed" % (rel, anim["name"]))
                            for a, b in zip(old["times"], new["times"]):
                                if abs(a * 0.5 - b) > 1e-5:
                                    problems.append("%s %s: %s -> %s" % (rel, anim["name"], a, b))
                                    break
        assert not problems, "\n".join(problems[:20])

    def every_scene_in_place_keeps_its_bytes():
        scenes = [rel for rel in assets(project) if rel.endswith(".tscn")]
        assert scenes, "no scenes in the shared data"
        problems = []
        tried = 0
        for rel in scenes:
            path = os.path.join(project, rel)
            with open(path, "rb") as f:
                original = f.read()
            code, out, err = c.cli("inspect", path)
            if code != 0:
                problems.append("%s: %s" % (rel, err))
                continue
            for anim in json.loads(out)["animations"]:
                tried += 1
                label = "%s %s" % (rel, anim["name"])
                length = anim["length"]
                same = write_map(project, "same.json", [0.0, length], [0.0, length])
                code, _, err = c.cli("retime", path, "--animation", anim["name"], "--timemap", same)
                with open(path, "rb") as f:
                    if code != 0 or f.read() != original or os.path.exists(path + ".bak"):
                        problems.append("%s: an identity retime is not byte-identical (%s)" % (label, err))
                # Over every key (spinning has one past its length), so all scale;
                # a RESET of 1 ms is stretched (Godot's shortest clip is 1 ms).
                end = max([length] + [t for track in anim["tracks"] for t in track["times"]])
                factor = 0.5 if length * 0.5 >= 0.001 else 2.0
                half = write_map(project, "half.json", [0.0, end], [0.0, end * factor])
                code, _, err = c.cli("retime", path, "--animation", anim["name"], "--timemap", half)
                if code != 0:
                    problems.append("%s: %s" % (label, err))
                    continue
                with open(path, "rb") as f:
                    changed = f.read()
                with open(path + ".bak", "rb") as f:
                    if f.read() != original:
                        problems.append("%s: the backup is not the original" % label)
                problems += ["%s: %s" % (label, p) for p in outside_changes(original, changed, anim["name"])]
                code, out2, err = c.cli("inspect", path, "--animation", anim["name"])
                got = json.loads(out2)["animations"][0] if code == 0 else None
                if got is None:
                    problems.append("%s: the result does not load: %s" % (label, err))
                else:
                    for old, new in zip(anim["tracks"], got["tracks"]):
                        if len(old["times"]) != len(new["times"]) or any(
                                abs(a * factor - b) > 1e-5 for a, b in zip(old["times"], new["times"])):
                            problems.append("%s: %s keys %s -> %s" % (label, old["path"], old["times"], new["times"]))
                with open(path, "wb") as f:
                    f.write(original)
                os.remove(path + ".bak")
        assert tried, "no animations tried"
        assert not problems, "\n".join(problems[:20])
        print("    %d animations in %d scenes" % (tried, len(scenes)))

    def path_with_png():
        png = os.path.join(project, "chart.png")
        code, out, err = c.cli("path", ball, "--animation", "hop", "--feature", "Coin", "--png", png)
        assert code == 0, err
        data = json.loads(out)
        expected = int(2.0 * data["samples_per_second"]) + 1
        assert len(data["times"]) == len(data["points"]) == expected, len(data["times"])
        assert data["points"][0] == [100.0, 400.0, 0.0], data["points"][0]
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", "a PNG was written"

    def bone_path():
        fox = "res://data/gltf/Fox/Fox.glb"
        if not os.path.exists(os.path.join(project, "data", "gltf", "Fox", "Fox.glb")):
            raise AssertionError("Fox.glb is missing from the shared data")
        code, out, err = c.cli("inspect", fox)
        assert code == 0, err
        names = [a["name"] for a in json.loads(out)["animations"]]
        bone_tracks = [t["path"] for t in json.loads(out)["animations"][0]["tracks"]]
        skeleton, bone = bone_tracks[0].split(":")
        code, out, err = c.cli("path", fox, "--animation", names[0], "--feature", skeleton + ":" + bone)
        assert code == 0, err
        pts = json.loads(out)["points"]
        assert len(pts) > 10 and len({tuple(p) for p in pts}) > 1, "the bone moves"

    for name, fn in [
        ("identity_round_trip", identity_round_trip),
        ("known_map", known_map),
        ("stable_json", stable_json),
        ("bad_inputs_change_nothing", bad_inputs),
        ("every_asset_inspects", every_asset_inspects),
        ("every_asset_retimes", every_asset_retimes),
        ("every_scene_in_place_keeps_its_bytes", every_scene_in_place_keeps_its_bytes),
        ("path_with_png", path_with_png),
        ("bone_path", bone_path),
    ]:
        c.case(name, fn)
    shutil.rmtree(project, ignore_errors=True)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
