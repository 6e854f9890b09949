#!/usr/bin/env python3
"""The kept timing from the command line: `tools/dev timing`, and `retime`
with --tracks, --keep-length and --restart-timing, on a throwaway project.

Prints a line per test and closes with "N passed, N failed".
"""
import bisect
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_cli  # noqa: E402  (the command-line tests' project and helpers)

GODOT = os.environ["GODOT"]

# Two clips of one family: a looping walk and a run, three tracks each, keys
# equally spaced.
FAMILY = """[gd_scene load_steps=4 format=3]

[sub_resource type="Animation" id="Animation_walk"]
resource_name = "walk"
length = 2.0
loop_mode = 1
tracks/0/type = "value"
tracks/0/imported = false
tracks/0/enabled = true
tracks/0/path = NodePath("Body:position")
tracks/0/interp = 1
tracks/0/loop_wrap = true
tracks/0/keys = {
"times": PackedFloat32Array(0, 0.5, 1, 1.5, 2),
"transitions": PackedFloat32Array(1, 1, 1, 1, 1),
"update": 0,
"values": [Vector2(0, 0), Vector2(10, 5), Vector2(20, 0), Vector2(30, 5), Vector2(40, 0)]
}
tracks/1/type = "value"
tracks/1/imported = false
tracks/1/enabled = true
tracks/1/path = NodePath("Body/Arm:rotation")
tracks/1/interp = 1
tracks/1/loop_wrap = true
tracks/1/keys = {
"times": PackedFloat32Array(0, 1, 2),
"transitions": PackedFloat32Array(1, 1, 1),
"update": 0,
"values": [0.0, 1.0, 0.0]
}
tracks/2/type = "value"
tracks/2/imported = false
tracks/2/enabled = true
tracks/2/path = NodePath("Shadow:scale")
tracks/2/interp = 1
tracks/2/loop_wrap = true
tracks/2/keys = {
"times": PackedFloat32Array(0, 0.25, 1.25, 2),
"transitions": PackedFloat32Array(1, 1, 1, 1),
"update": 0,
"values": [Vector2(1, 1), Vector2(2, 2), Vector2(1, 1), Vector2(1, 1)]
}

[sub_resource type="Animation" id="Animation_run"]
resource_name = "run"
length = 2.0
loop_mode = 1
tracks/0/type = "value"
tracks/0/imported = false
tracks/0/enabled = true
tracks/0/path = NodePath("Body:position")
tracks/0/interp = 1
tracks/0/loop_wrap = true
tracks/0/keys = {
"times": PackedFloat32Array(0, 0.5, 1, 1.5, 2),
"transitions": PackedFloat32Array(1, 1, 1, 1, 1),
"update": 0,
"values": [Vector2(0, 0), Vector2(20, 8), Vector2(40, 0), Vector2(60, 8), Vector2(80, 0)]
}

[sub_resource type="AnimationLibrary" id="AnimationLibrary_1"]
_data = {
&"run": SubResource("Animation_run"),
&"walk": SubResource("Animation_walk")
}

[node name="Walker" type="Node2D"]

[node name="Body" type="Node2D" parent="."]

[node name="Arm" type="Node2D" parent="Body"]

[node name="Shadow" type="Node2D" parent="."]

[node name="Player" type="AnimationPlayer" parent="."]
libraries = {
&"": SubResource("AnimationLibrary_1")
}
"""

# Loads a scene in a project without the addon and prints what it holds.
PLAIN_LOAD = """extends SceneTree

func _initialize() -> void:
	var scene: PackedScene = load("res://family.tscn")
	var root: Node = scene.instantiate()
	var walk: Animation = (root.get_node("Player") as AnimationPlayer).get_animation("walk")
	var data: Dictionary = walk.get_meta("dragimation_timing")
	print("LOADED %d %s %d" % [walk.track_get_key_count(0), data.format, data.passes.size()])
	root.free()
	quit()
"""


def playback_at(source, playback, s):
    """DragimationTimeMap.playback_at: the first playback reaching s."""
    if s < source[0]:
        return playback[0] + (s - source[0])
    if s > source[-1]:
        return playback[-1] + (s - source[-1])
    j = bisect.bisect_left(source, s)
    if source[j] == s or j == 0:
        return playback[j]
    rate = (playback[j] - playback[j - 1]) / (source[j] - source[j - 1])
    return playback[j - 1] + (s - source[j - 1]) * rate


def main():
    project = test_cli.make_project()
    c = test_cli.Checks(project)
    c.prefix = "timing_cli"
    originals = {}

    def fresh(name):
        path = os.path.join(project, name)
        with open(path, "w") as f:
            f.write(FAMILY)
        return path

    def inspect(path, animation):
        code, out, err = c.cli("inspect", path, "--animation", animation)
        assert code == 0, err
        return json.loads(out)["animations"][0]

    def timing(path, animation):
        code, out, err = c.cli("timing", path, "--animation", animation)
        assert code == 0, err
        data = json.loads(out)
        assert set(data) == {"format", "version", "source", "playback"}, data.keys()
        assert data["format"] == "dragimation-time-map" and data["version"] == 1, data
        return data

    def retime(path, animation, m, *extra):
        code, out, err = c.cli("retime", path, "--animation", animation, "--timemap", m, *extra)
        assert code == 0, err
        return json.loads(out)

    def no_timing_is_the_identity():
        scene = fresh("plain.tscn")
        data = timing(scene, "walk")
        assert data["source"] == [0.0, 2.0] and data["playback"] == [0.0, 2.0], data

    def retimes_compose_into_the_timing():
        scene = fresh("composed.tscn")
        originals.update({t["path"]: t["times"] for t in inspect(scene, "walk")["tracks"]})
        first = test_cli.write_map(project, "first.json", [0.0, 1.0, 2.0], [0.0, 0.4, 2.4])
        second = test_cli.write_map(project, "second.json", [0.0, 0.5, 2.4], [0.0, 1.5, 2.0])
        retime(scene, "walk", first)
        retime(scene, "walk", second)
        data = timing(scene, "walk")
        now = inspect(scene, "walk")
        problems = []
        for track in now["tracks"]:
            for s, t in zip(originals[track["path"]], track["times"]):
                expected = playback_at(data["source"], data["playback"], s)
                if abs(expected - t) > 1e-5:
                    problems.append("%s: original %s -> %s now, the timing says %s" % (track["path"], s, t, expected))
        assert not problems, "\n".join(problems)
        assert abs(now["length"] - playback_at(data["source"], data["playback"], 2.0)) < 1e-5, now["length"]
        with open(scene) as f:
            text = f.read()
        assert text.count("metadata/dragimation_timing = ") == 1, "recorded once, in the walk"
        assert "ExtResource" not in text and "Script" not in text, "no script reference"

    def the_scene_loads_without_the_addon():
        scene = os.path.join(project, "composed.tscn")
        bare = tempfile.mkdtemp(prefix="dragimation-bare-")
        try:
            with open(os.path.join(bare, "project.godot"), "w") as f:
                f.write('config_version=5\n\n[application]\n\nconfig/name="bare"\n')
            shutil.copy(scene, os.path.join(bare, "family.tscn"))
            with open(os.path.join(bare, "load.gd"), "w") as f:
                f.write(PLAIN_LOAD)
            p = subprocess.run([GODOT, "--headless", "--path", bare, "-s", "res://load.gd"], capture_output=True,
                               text=True, timeout=120)
            assert "LOADED 5 dragimation-timing 2" in p.stdout, p.stdout + p.stderr
            errors = [line for line in p.stderr.splitlines() if "ERROR" in line]
            assert not errors, errors
        finally:
            shutil.rmtree(bare, ignore_errors=True)

    def identity_records_nothing():
        scene = fresh("identity.tscn")
        identity = test_cli.write_map(project, "identity2.json", [0.0, 2.0], [0.0, 2.0])
        retime(scene, "walk", identity)
        with open(scene) as f:
            assert "dragimation_timing" not in f.read()
        data = timing(scene, "walk")
        assert data["playback"] == [0.0, 2.0], data

    def tracks_glob_keeps_the_others():
        scene = fresh("scoped.tscn")
        before = {t["path"]: t for t in inspect(scene, "walk")["tracks"]}
        m = test_cli.write_map(project, "slow.json", [0.0, 1.0, 2.0], [0.0, 1.5, 2.0])
        retime(scene, "walk", m, "--tracks", "Body*")
        after = {t["path"]: t for t in inspect(scene, "walk")["tracks"]}
        assert after["Shadow:scale"] == before["Shadow:scale"], "an unmatched track keeps every key"
        assert after["Body:position"]["times"] == [0.0, 0.75, 1.5, 1.75, 2.0], after["Body:position"]["times"]
        assert after["Body/Arm:rotation"]["times"] == [0.0, 1.5, 2.0], after["Body/Arm:rotation"]["times"]
        assert after["Body:position"]["transitions"] == before["Body:position"]["transitions"]

    # A scoped timing that makes the clip faster leaves the tracks out of
    # scope, keyed at the clip's end, as they were; the clip keeps the length
    # they need (it was refused: "put it in the scope or keep the length").
    def scoped_faster_keeps_the_others_and_the_length():
        scene = fresh("scoped_faster.tscn")
        before = {t["path"]: t for t in inspect(scene, "walk")["tracks"]}
        m = test_cli.write_map(project, "shrink.json", [0.0, 2.0], [0.0, 1.0])
        retime(scene, "walk", m, "--tracks", "Body*")
        now = inspect(scene, "walk")
        after = {t["path"]: t for t in now["tracks"]}
        assert after["Shadow:scale"] == before["Shadow:scale"], "out of scope: every key as it was"
        assert after["Body:position"]["times"] == [0.0, 0.25, 0.5, 0.75, 1.0], after["Body:position"]["times"]
        assert now["length"] == 2.0, now["length"]

    def keep_length():
        scene = fresh("kept.tscn")
        m = test_cli.write_map(project, "longer.json", [0.0, 1.0, 2.0], [0.0, 2.0, 3.0])
        retime(scene, "walk", m, "--keep-length")
        now = inspect(scene, "walk")
        assert now["length"] == 2.0, now["length"]
        times = now["tracks"][0]["times"]
        expected = [0.0, 1.0 * 2 / 3, 2.0 * 2 / 3, 2.5 * 2 / 3, 2.0]
        assert all(abs(a - b) < 1e-6 for a, b in zip(times, expected)), times
        data = timing(scene, "walk")
        assert data["playback"][-1] == 2.0, data

    def reuse_on_another_clip():
        scene = fresh("family.tscn")
        m = test_cli.write_map(project, "acted.json", [0.0, 0.5, 2.0], [0.0, 1.0, 2.2])
        retime(scene, "walk", m, "--keep-length")
        saved = os.path.join(project, "walk_timing.json")
        with open(saved, "w") as f:
            json.dump(timing(scene, "walk"), f)
        retime(scene, "run", saved)
        walk = inspect(scene, "walk")["tracks"][0]["times"]
        run = inspect(scene, "run")["tracks"][0]["times"]
        # The kept timing is stored within 0.1 ms of the walk's (its times
        # rounded to 0.1 us): the run's keys are the walk's within that.
        assert len(walk) == len(run) and all(abs(a - b) <= 1e-4 for a, b in zip(walk, run)), \
            "the run keeps in step with the walk: %s vs %s" % (walk, run)
        assert inspect(scene, "run")["length"] == 2.0

    def changed_keys_refused_then_restarted():
        scene = fresh("changed.tscn")
        m = test_cli.write_map(project, "half2.json", [0.0, 2.0], [0.0, 1.0])
        retime(scene, "walk", m)
        with open(scene) as f:
            text = f.read()
        # Add a key to the walk's first track by hand, as an animator would.
        text = text.replace('"times": PackedFloat32Array(0, 0.25, 0.5, 0.75, 1),',
                            '"times": PackedFloat32Array(0, 0.25, 0.5, 0.75, 0.9, 1),', 1)
        text = text.replace('Vector2(30, 5), Vector2(40, 0)]', 'Vector2(30, 5), Vector2(35, 2), Vector2(40, 0)]', 1)
        text = text.replace('"transitions": PackedFloat32Array(1, 1, 1, 1, 1),',
                            '"transitions": PackedFloat32Array(1, 1, 1, 1, 1, 1),', 1)
        assert "0.9, 1)" in text, "the hand edit applied"
        with open(scene, "w") as f:
            f.write(text)
        before = test_cli.tree_hashes(project)
        for args in (["retime", scene, "--animation", "walk", "--timemap", m],
                     ["timing", scene, "--animation", "walk"]):
            code, out, err = c.cli(*args)
            assert code == 1, "%s: exit %d" % (args[0], code)
            assert len(err) == 1 and "added or removed" in err[0], err
        assert "--restart-timing" in c.cli("retime", scene, "--animation", "walk", "--timemap", m)[2][0]
        assert test_cli.tree_hashes(project) == before, "nothing written"
        note = retime(scene, "walk", m, "--restart-timing")
        assert "dropped" in note.get("timing", ""), note
        data = timing(scene, "walk")
        assert data["playback"] == [0.0, 1.0], data

    def bad_inputs():
        scene = fresh("bad.tscn")
        good = test_cli.write_map(project, "good2.json", [0.0, 2.0], [0.0, 3.0])
        late = test_cli.write_map(project, "late.json", [0.0, 2.0], [0.5, 3.0])
        cases = [
            ("no match", ["retime", scene, "--animation", "walk", "--timemap", good, "--tracks", "Nobody*"],
             "no track"),
            ("tracks without value", ["retime", scene, "--animation", "walk", "--timemap", good, "--tracks"],
             "needs a value"),
            ("late start", ["retime", scene, "--animation", "walk", "--timemap", late, "--keep-length"],
             "does not start at 0"),
            ("timing without animation", ["timing", scene], "needs --animation"),
            ("timing of nothing", ["timing", scene, "--animation", "fly"], "no animation"),
        ]
        with open(scene, "a") as f:
            f.write("")
        hashes = test_cli.tree_hashes(project)
        problems = []
        for label, args, expected in cases:
            code, out, err = c.cli(*args)
            if code == 0:
                problems.append("%s: exit 0" % label)
            if len(err) != 1 or expected not in err[0]:
                problems.append("%s: stderr %r (wanted one line with %r)" % (label, err, expected))
        changed = sorted(k for k, v in test_cli.tree_hashes(project).items() if hashes.get(k) != v)
        if changed:
            problems.append("files changed: %s" % changed)
        assert not problems, "\n".join(problems)

    def inbetweens():
        scene = fresh("inbetweens.tscn")
        before = {t["path"]: t for t in inspect(scene, "walk")["tracks"]}
        ease = test_cli.write_map(project, "ease.json", [0.0, 0.5, 1.0, 1.5, 2.0], [0.0, 0.9, 1.5, 1.8, 2.0])
        retime(scene, "walk", ease, "--tracks", "Body/Arm*", "--inbetweens", "0")
        after = {t["path"]: t for t in inspect(scene, "walk")["tracks"]}
        assert after["Body:position"] == before["Body:position"], "out of scope: no in-betweens"
        times = after["Body/Arm:rotation"]["times"]
        # Keys 0, 1, 2 s go to 0, 1.5, 2; the map bends at 0.9 and 1.8 s (the
        # clip's frames are 1/30 s): in-betweens there, on a frame.
        assert len(times) == 5, times
        for got, want in zip(times, [0.0, 0.9, 1.5, 1.8, 2.0]):
            assert abs(got - want) < 1.0 / 30 + 1e-6, times
        for bad in ["abc", "-1", "nan", "inf"]:
            code, _, err = c.cli("retime", scene, "--animation", "walk", "--timemap", ease, "--inbetweens", bad)
            assert code == 1 and len(err) == 1 and "--inbetweens needs" in err[0], (bad, err)

    def real_asset_scoped_and_kept():
        fox = "res://data/gltf/Fox/Fox.glb"
        assert os.path.exists(os.path.join(project, "data", "gltf", "Fox", "Fox.glb")), "Fox.glb is missing"
        clips = [a for a in json.loads(c.cli("inspect", fox)[1])["animations"] if not a["name"].endswith("RESET")]
        clip = clips[0]
        glob = clip["tracks"][0]["path"]
        length = clip["length"]
        data = timing(fox, clip["name"])
        assert data["source"] == [0.0, length] and data["playback"] == [0.0, length], "an import has no timing"
        m = test_cli.write_map(project, "fox.json", [0.0, length / 2, length], [0.0, length * 0.7, length * 1.2])
        out = os.path.join(project, "fox_clip.tres")
        retime(fox, clip["name"], m, "--out", out, "--tracks", glob, "--keep-length")
        got = inspect(out, json.loads(c.cli("inspect", out)[1])["animations"][0]["name"])
        assert abs(got["length"] - length) < 1e-6, (got["length"], length)
        changed = [t["path"] for t, o in zip(got["tracks"], clip["tracks"]) if t["times"] != o["times"]]
        assert changed and set(changed) == {glob}, "only %s retimed, got %s" % (glob, changed[:5])
        for t, o in zip(got["tracks"], clip["tracks"]):
            assert t["path"] == o["path"] and len(t["times"]) == len(o["times"]), t["path"]
        kept = timing(out, got["name"])
        assert abs(playback_at(kept["source"], kept["playback"], length) - length) < 1e-9, "the kept map keeps the length"

    def hand_broken_record_refused():
        scene = fresh("broken.tscn")
        m = test_cli.write_map(project, "third.json", [0.0, 2.0], [0.0, 1.0])
        retime(scene, "walk", m)
        with open(scene) as f:
            text = f.read()
        text = re.sub(r'"format": "dragimation-timing"', '"format": "something-else"', text)
        with open(scene, "w") as f:
            f.write(text)
        before = test_cli.tree_hashes(project)
        for args in (["retime", scene, "--animation", "walk", "--timemap", m], ["timing", scene, "--animation", "walk"]):
            code, _, err = c.cli(*args)
            assert code == 1 and len(err) == 1 and "not valid" in err[0], err
        assert test_cli.tree_hashes(project) == before

    def text_beyond_ascii_edited_as_ascii_is():
        # The edit works on the file's bytes when each character is one byte
        # and on its text otherwise: both must write the same edit.
        name = "K\u00f6rper \u2713"
        plain = fresh("plain_names.tscn")
        wide = os.path.join(project, "wide_names.tscn")
        with open(wide, "w", encoding="utf-8") as f:
            f.write(FAMILY.replace("Body", name))
        m = test_cli.write_map(project, "wide.json", [0.0, 0.7, 2.0], [0.0, 1.1, 2.6])
        for scene in (plain, wide):
            retime(scene, "walk", m)
            retime(scene, "run", m)
        with open(plain, encoding="utf-8") as f:
            plain_text = f.read()
        with open(wide, encoding="utf-8") as f:
            wide_text = f.read()
        assert name in wide_text and "metadata/dragimation_timing" in wide_text, "retimed, names kept"
        assert wide_text.replace(name, "Body") == plain_text, "the same edit whatever the characters"

    def scene_text_changed_by_hand_gets_the_plain_edit():
        # What the tool does not own stays byte for byte: a scene changed by
        # hand (CRLF lines, no last newline, a section before the clips whose
        # string has lines like a header and a length, text beyond ASCII
        # after them) gets the edit of the plain scene, changed the same way.
        note = ('[sub_resource type="Resource" id="Note_1"]\n'
                'metadata/note = "x \\"q\\"\n[sub_resource type=\\"Animation\\"]\nlength = 9.0\n\\\\"\n\n')
        changes = {
            "crlf": lambda t: t.replace("\n", "\r\n"),
            "no_last_newline": lambda t: t.rstrip("\n"),
            "note_before": lambda t: t.replace("[sub_resource", note + "[sub_resource", 1),
            "beyond_ascii_after": lambda t: t.replace(
                '[node name="Walker" type="Node2D"]\n',
                '[node name="Walker" type="Node2D"]\neditor_description = "K\u00f6rper \u2603 [x]"\n'),
        }
        m = test_cli.write_map(project, "by_hand.json", [0.0, 0.7, 2.0], [0.0, 1.1, 2.6])
        plain = fresh("by_hand_plain.tscn")
        retime(plain, "walk", m)
        with open(plain, "rb") as f:
            expected = f.read().decode("utf-8")
        for label, change in changes.items():
            scene = os.path.join(project, "by_hand_%s.tscn" % label)
            with open(scene, "wb") as f:
                f.write(change(FAMILY).encode("utf-8"))
            retime(scene, "walk", m)
            with open(scene, "rb") as f:
                got = f.read()
            assert got == change(expected).encode("utf-8"), "%s: the plain scene's edit" % label
        bom = os.path.join(project, "by_hand_bom.tscn")
        with open(bom, "wb") as f:
            f.write(b"\xef\xbb\xbf" + FAMILY.encode("utf-8"))
        before = test_cli.tree_hashes(project)
        code, _, err = c.cli("retime", bom, "--animation", "walk", "--timemap", m)
        # Godot's own loader stops at the BOM, before the tool's check of the text.
        assert code == 1 and len(err) == 1 and "by_hand_bom.tscn could not be loaded" in err[0], err
        assert test_cli.tree_hashes(project) == before, "a refused scene and the project stay"

    for name, fn in [
        ("no_timing_is_the_identity", no_timing_is_the_identity),
        ("retimes_compose_into_the_timing", retimes_compose_into_the_timing),
        ("the_scene_loads_without_the_addon", the_scene_loads_without_the_addon),
        ("identity_records_nothing", identity_records_nothing),
        ("tracks_glob_keeps_the_others", tracks_glob_keeps_the_others),
        ("scoped_faster_keeps_the_others_and_the_length", scoped_faster_keeps_the_others_and_the_length),
        ("keep_length", keep_length),
        ("reuse_on_another_clip", reuse_on_another_clip),
        ("changed_keys_refused_then_restarted", changed_keys_refused_then_restarted),
        ("bad_inputs_change_nothing", bad_inputs),
        ("hand_broken_record_refused", hand_broken_record_refused),
        ("inbetweens", inbetweens),
        ("real_asset_scoped_and_kept", real_asset_scoped_and_kept),
        ("text_beyond_ascii_edited_as_ascii_is", text_beyond_ascii_edited_as_ascii_is),
        ("scene_text_changed_by_hand_gets_the_plain_edit", scene_text_changed_by_hand_gets_the_plain_edit),
    ]:
        c.case(name, fn)
    shutil.rmtree(project, ignore_errors=True)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
