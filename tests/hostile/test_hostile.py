#!/usr/bin/env python3
"""The command line (tools/dev retime|path) used as a hostile user would:
concurrent runs on one file, a full disk, planted symlinks, killed runs,
existing targets, ambiguous names and broken inputs.

Every refusal must exit non-zero with one stderr line naming the file and
leave every input byte-identical; every success must leave a file that loads
and holds the retime. Builds a small throwaway project with the addon.
Prints a line per test and closes with "N passed, N failed".
"""
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEV = os.path.join(REPO, "tools", "dev")
GODOT = os.environ["GODOT"]
sys.path.insert(0, os.path.join(REPO, "tools"))
import test_checks  # noqa: E402  (a sibling tool, found through the path above)

MAP = {"format": "dragimation-time-map", "version": 1}


def scene(keys=5, name="hop", extra_section="", extra_nodes="", length=None):
    """A text scene with one AnimationPlayer and one value track of `keys` keys 0.5 s apart."""
    times = ", ".join(repr_float(i * 0.5) for i in range(keys))
    length = length if length is not None else (keys - 1) * 0.5
    return """[gd_scene format=3 uid="uid://hostile%d"]

[ext_resource type="Script" uid="uid://gone" path="res://missing_script.gd" id="1_gone"]
%s
[sub_resource type="Animation" id="Animation_a"]
resource_name = "%s"
length = %s
tracks/0/type = "value"
tracks/0/imported = false
tracks/0/enabled = true
tracks/0/path = NodePath("Ball:position")
tracks/0/interp = 1
tracks/0/loop_wrap = true
tracks/0/keys = {
"times": PackedFloat32Array(%s),
"transitions": PackedFloat32Array(%s),
"update": 0,
"values": [%s]
}

[sub_resource type="AnimationLibrary" id="AnimationLibrary_a"]
_data = {
&"%s": SubResource("Animation_a")
}

[node name="Level" type="Node2D"]
script = ExtResource("1_gone")
target = NodePath("Ball")

[node name="Ball" type="Node2D" parent="."]

[node name="Player" type="AnimationPlayer" parent="."]
libraries/ = SubResource("AnimationLibrary_a")
%s
[connection signal="animation_finished" from="Player" to="." method="_on_done"]
""" % (keys, extra_section, name, repr_float(length), times, ", ".join(["1"] * keys),
       ", ".join("Vector2(%d, %d)" % (i, i % 7) for i in range(keys)), name, extra_nodes)


def repr_float(x):
    return "%g" % x if x != int(x) else "%d" % x


def make_project():
    root = tempfile.mkdtemp(prefix="dragimation-hostile-")
    with open(os.path.join(root, "project.godot"), "w") as f:
        f.write('config_version=5\n\n[application]\n\nconfig/name="Dragimation hostile test"\n')
    shutil.copytree(os.path.join(REPO, "addons", "dragimation"), os.path.join(root, "addons", "dragimation"),
                    ignore=shutil.ignore_patterns("*.import", "*.uid"))
    os.makedirs(os.path.join(root, ".godot"))
    with open(os.path.join(root, ".godot", "extension_list.cfg"), "w") as f:
        f.write("res://addons/dragimation/dragimation.gdextension\n")
    subprocess.run([GODOT, "--headless", "--path", root, "--import"], capture_output=True, timeout=300)
    return root


class Hostile(test_checks.Checks):
    """Cases that run the command line in one throwaway project."""

    def __init__(self, project):
        super().__init__("hostile")
        self.project = project
        self.n = 0

    def path(self, *parts):
        return os.path.join(self.project, *parts)

    def fresh_dir(self):
        """A new empty folder inside the project for one case."""
        self.n += 1
        d = self.path("case%d" % self.n)
        os.makedirs(d)
        return d

    def write(self, path, text):
        with open(path, "w") as f:
            f.write(text)
        return path

    def map(self, folder, factor, name=None, source=None):
        data = dict(MAP, source=source or [0.0, 1e6], playback=[0.0, 1e6 * factor])
        return self.write(os.path.join(folder, name or "map_%s.json" % factor), json.dumps(data))

    def run(self, *args, env=None, timeout=300, cwd=None):
        p = subprocess.run([DEV, *args, "--project", self.project], capture_output=True, text=True,
                           timeout=timeout, env=env, cwd=cwd)
        return p.returncode, p.stdout, [line for line in p.stderr.splitlines() if line.strip()]

    def start(self, *args):
        return subprocess.Popen([DEV, *args, "--project", self.project], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)

    def inspect(self, path, animation="hop"):
        code, out, err = self.run("inspect", path, "--animation", animation)
        assert code == 0, "%s does not load: %s" % (path, err)
        return json.loads(out)["animations"][0]


def snapshot(folder):
    """Every file under folder (symlinks as their target name) -> bytes."""
    out = {}
    for dirpath, dirs, files in os.walk(folder):
        for name in files + [d for d in dirs if os.path.islink(os.path.join(dirpath, d))]:
            p = os.path.join(dirpath, name)
            rel = os.path.relpath(p, folder)
            if os.path.islink(p):
                out[rel] = ("link", os.readlink(p))
            else:
                with open(p, "rb") as f:
                    out[rel] = f.read()
    return out


def without_timing(text):
    """text less the metadata/dragimation_timing property a retime records in
    the Animation it retimes (a value that spans lines up to its closing
    brace), and the line break the property was added after."""
    lines = text.split("\n")
    out, inside = [], False
    for line in lines:
        if line.startswith("metadata/dragimation_timing = "):
            inside = not line.endswith("}") and line.endswith("{")
            continue
        if inside:
            inside = line != "}"
            continue
        out.append(line)
    return "\n".join(out)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def ours_left(folder):
    """Temporary files and lock folders of ours left in folder."""
    return [n for n in os.listdir(folder) if ".dragimation-" in n or n.endswith(("-new", "-dead"))]


def animation_length(text):
    m = re.search(r'\[sub_resource type="Animation" id="Animation_a"\]\n(?:.*\n)*?length = (\S+)', text)
    return float(m.group(1))


def refusal(c, args, must_say, keep, name_in_line=None):
    """Runs args; asserts a non-zero exit, one stderr line containing must_say
    (and the file name), and every file under keep byte-identical."""
    before = snapshot(keep)
    code, out, err = c.run(*args)
    assert code != 0, "exit 0 for %s: %s" % (args, out)
    assert len(err) == 1, "stderr is not one line: %r" % err
    assert err[0].startswith("dragimation: "), err
    for word in ([must_say] if isinstance(must_say, str) else must_say):
        assert word in err[0], "%r not in %r" % (word, err[0])
    if name_in_line:
        assert name_in_line in err[0], "the line does not name %s: %r" % (name_in_line, err[0])
    after = snapshot(keep)
    assert before == after, "files changed on refusal: %s" % sorted(
        k for k in set(before) | set(after) if before.get(k) != after.get(k))
    return err[0]


def main():
    project = make_project()
    c = Hostile(project)

    def concurrent(n):
        def case():
            d = c.fresh_dir()
            target = c.write(os.path.join(d, "shared.tscn"), scene(keys=400))
            original = read(target)
            factors = [1.5, 0.8, 1.25, 0.9, 1.1, 0.7, 1.3, 0.95][:n]
            maps = [c.map(d, f) for f in factors]
            procs = [c.start("retime", target, "--animation", "hop", "--timemap", m) for m in maps]
            results = [p.communicate(timeout=300) + (p.returncode,) for p in procs]
            won = []
            for f, (out, err, code) in zip(factors, results):
                lines = [x for x in err.splitlines() if x.strip()]
                if code == 0:
                    won.append(f)
                else:
                    assert len(lines) == 1 and lines[0].startswith("dragimation: "), "a refusal: %r" % lines
            assert won, "no run succeeded"
            backups = sorted(glob.glob(target + ".bak*"), key=lambda p: (len(p), p))
            assert len(backups) == len(won), "%d backups for %d successes: %s" % (len(backups), len(won), backups)
            assert read(backups[0]) == original, "the first backup is not the original"
            chain = [read(b).decode() for b in backups] + [read(target).decode()]
            used = []
            for before, after in zip(chain, chain[1:]):
                ratio = animation_length(after) / animation_length(before)
                match = [f for f in won if abs(f - ratio) < 1e-5 and f not in used]
                assert match, "a step of the chain scaled by %s, not by a retime that succeeded %s" % (ratio, won)
                used.append(match[0])
            assert sorted(used) == sorted(won), "steps %s, successes %s" % (used, won)
            product = 1.0
            for f in won:
                product *= f
            got = c.inspect(target)["tracks"][0]["times"]
            assert len(got) == 400, "key count %d" % len(got)
            for i, t in enumerate(got):
                assert abs(t - i * 0.5 * product) <= 1e-4 * max(1.0, t), "key %d at %s, wanted %s" % (
                    i, t, i * 0.5 * product)
            assert not ours_left(d), "left behind: %s" % ours_left(d)
            print("    %d runs: %d succeeded, applied in order %s" % (n, len(won), used))
        return case

    def full_disk():
        if os.geteuid() != 0:
            raise AssertionError("needs root to mount a tmpfs")
        d = c.fresh_dir()
        disk = os.path.join(d, "disk")
        os.makedirs(disk)
        text = scene(keys=6000)
        size = len(text.encode())
        half = c.map(d, 0.5)
        seen = {"ok": 0, "refused": 0}
        # From room for the original only to room for everything, in pages.
        pages = (size + 4095) // 4096
        for extra in list(range(0, 2 * pages + 6, max(1, pages // 6))) + [3 * pages + 8]:
            kib = (pages + extra) * 4
            subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%dk" % kib, "tmpfs", disk], check=True)
            try:
                target = c.write(os.path.join(disk, "s.tscn"), text)
                code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", half)
                files = sorted(os.listdir(disk))
                if code == 0:
                    seen["ok"] += 1
                    assert read(target + ".bak") == text.encode(), "%d KiB: the backup is not complete" % kib
                    got = c.inspect(target)["tracks"][0]["times"]
                    assert len(got) == 6000 and abs(got[-1] - 5999 * 0.25) < 1e-3, "%d KiB: result wrong" % kib
                else:
                    seen["refused"] += 1
                    assert read(target) == text.encode(), "%d KiB: the original changed" % kib
                    assert len(err) == 1 and "s.tscn" in err[0], "%d KiB: stderr %r" % (kib, err)
                    # The cause's own words reach the line, not only that it failed.
                    assert re.search(r"disk|room|space", err[0]), "%d KiB: no cause in %r" % (kib, err)
                    assert files == ["s.tscn"], "%d KiB: left %s" % (kib, files)
                assert not ours_left(disk), "%d KiB: left %s" % (kib, ours_left(disk))
            finally:
                subprocess.run(["umount", disk], check=True)
        assert seen["ok"] and seen["refused"], "the sizes did not cover both ends: %s" % seen
        print("    %s (original %d bytes)" % (seen, size))

    def backups_are_numbered():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        states = [read(target)]
        for f in (2.0, 0.5, 3.0):
            code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, f))
            assert code == 0, err
            assert json.loads(out)["backup"].endswith((".bak", ".bak.2", ".bak.3")), out
            states.append(read(target))
        assert read(target + ".bak") == states[0], "the first backup was overwritten"
        assert read(target + ".bak.2") == states[1]
        assert read(target + ".bak.3") == states[2]
        assert len(set(states)) == 4, "every retime changed the file"

    def identity_is_byte_identical():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene(keys=50))
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 1.0))
        assert code == 0, err
        assert read(target) == scene(keys=50).encode(), "an identity retime changed the file"
        assert not os.path.exists(target + ".bak"), "no backup for a retime that changes nothing"

    def only_the_animation_changes():
        d = c.fresh_dir()
        tricky = '''
[sub_resource type="Animation" id="Animation_other"]
resource_name = "other"
tracks/0/type = "value"
tracks/0/imported = false
tracks/0/enabled = true
tracks/0/path = NodePath("Ball:modulate")
tracks/0/interp = 1
tracks/0/loop_wrap = true
tracks/0/keys = {
"times": PackedFloat32Array(0, 0.3),
"transitions": PackedFloat32Array(1, 1),
"update": 0,
"values": ["a
[sub_resource type=\\"Animation\\" id=\\"Animation_a\\"]
\\"times\\": PackedFloat32Array(0, 1)", "b"]
}
'''
        text = scene(extra_section=tricky, extra_nodes='\n[node name="Label" type="Label" parent="."]\n'
                     'text = "two\n[lines] length = 3"\n')
        # A library entry whose resource is gone stays as it is.
        text = text.replace('[ext_resource type="Script"',
                            '[ext_resource type="Animation" path="res://gone.tres" id="3_gone"]\n'
                            '[ext_resource type="Script"').replace(
            '&"hop": SubResource("Animation_a")', '&"gone": ExtResource("3_gone"),\n&"hop": SubResource("Animation_a")')
        target = c.write(os.path.join(d, "s.tscn"), text)
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 2.0))
        assert code == 0, err
        new = read(target).decode()
        assert '&"gone": ExtResource("3_gone")' in new
        expected = text.replace("length = 2\n", "length = 4.0\n").replace(
            '"times": PackedFloat32Array(0, 0.5, 1, 1.5, 2)', '"times": PackedFloat32Array(0, 1, 2, 3, 4)')
        # The retime records itself in the Animation's kept timing; nothing else moves.
        assert "metadata/dragimation_timing = {" in new, "the retime was recorded"
        new = without_timing(new)
        assert new == expected, "bytes outside the retimed values changed:\n%s" % "\n".join(
            line for line in new.splitlines() if line not in expected.splitlines())
        assert c.inspect(target)["tracks"][0]["times"] == [0, 1, 2, 3, 4]

    def out_targets():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        other = c.write(os.path.join(d, "other.tscn"), "not mine\n")
        m = c.map(d, 2.0)
        refusal(c, ["retime", target, "--animation", "hop", "--timemap", m, "--out", other],
                ["already exists", "--force"], d, "other.tscn")
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", m, "--out", other, "--force")
        assert code == 0, err
        assert c.inspect(other)["length"] == 4.0
        # --out naming the input another way is in place, with a backup.
        same = os.path.join(d, "..", os.path.basename(d), "s.tscn")
        original = read(target)
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", m, "--out", same)
        assert code == 0, err
        assert read(target + ".bak") == original, "--out equal to the input kept no backup"
        png = c.write(os.path.join(d, "chart.png"), "a scene, not a chart\n")
        refusal(c, ["path", target, "--animation", "hop", "--feature", "Ball", "--png", png],
                ["already exists", "--force"], d, "chart.png")
        code, out, err = c.run("path", target, "--animation", "hop", "--feature", "Ball", "--png", png, "--force")
        assert code == 0, err
        assert read(png)[:8] == b"\x89PNG\r\n\x1a\n"

    def symlinks_not_followed():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        victim = c.write(os.path.join(d, "victim.txt"), "keep me\n")
        os.symlink(victim, target + ".bak")
        os.chmod(target, 0o640)
        if os.geteuid() == 0:
            os.chown(target, 65534, 65534)
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 2.0))
        assert code == 0, err
        assert read(victim) == b"keep me\n", "the backup followed the planted symlink"
        assert os.path.islink(target + ".bak"), "the planted link was replaced"
        assert os.path.exists(target + ".bak.2"), "the backup went to the next free name"
        assert (os.stat(target).st_mode & 0o777) == 0o640, "mode %o" % (os.stat(target).st_mode & 0o777)
        assert (os.stat(target + ".bak.2").st_mode & 0o777) == 0o640
        if os.geteuid() == 0:
            owners = [(os.stat(p).st_uid, os.stat(p).st_gid) for p in (target, target + ".bak.2")]
            assert owners == [(65534, 65534)] * 2, "owners %s" % owners
        link = os.path.join(d, "link.tscn")
        os.symlink(target, link)
        # tools/dev resolves a linked input: the file linked to is retimed, the link stays.
        code, out, err = c.run("retime", link, "--animation", "hop", "--timemap", c.map(d, 2.0))
        assert code == 0, err
        assert os.path.islink(link) and os.readlink(link) == target, "the link was replaced"
        assert c.inspect(target)["length"] == 8.0

    def stale_leftovers_cleaned():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        dead = "99999999-1"
        temp = c.write(os.path.join(d, ".s.tscn.%s-00ff.dragimation-tmp.tscn" % dead), "half written")
        os.makedirs(os.path.join(d, ".s.tscn.%s-00aa-new" % dead))
        lock = os.path.join(d, ".s.tscn.dragimation-lock")
        os.makedirs(lock)
        c.write(os.path.join(lock, "owner"), "99999999 1")
        with open("/proc/self/stat") as f:
            mine = "%d-%s" % (os.getpid(), f.read().rsplit(")", 1)[1].split()[19])
        live = c.write(os.path.join(d, ".s.tscn.%s-00bb.dragimation-tmp.tscn" % mine), "a live run's")
        unrelated = c.write(os.path.join(d, ".s.tscn.notes"), "mine")
        start = time.time()
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 2.0))
        assert code == 0, err
        assert time.time() - start < 30, "waited for a dead holder's lock"
        assert not os.path.exists(temp) and not os.path.exists(lock), "stale leftovers stayed: %s" % ours_left(d)
        assert os.path.exists(live) and os.path.exists(unrelated), "removed what was not stale"

    def killed_runs_leave_whole_files():
        d = c.fresh_dir()
        text = scene(keys=60000)
        target = c.write(os.path.join(d, "s.tscn"), text)
        m = c.map(d, 0.5)
        outcomes = []
        left = 0
        names = set()
        for delay in (0.2, 0.5, 0.8, 1.1, 1.4, 1.7, 2.0, 2.5, 3.0):
            p = subprocess.Popen([GODOT, "--headless", "--path", project, "-s", "res://addons/dragimation/cli/cli.gd",
                                  "--", "retime", target, "--animation", "hop", "--timemap", m],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            p.wait()
            length = animation_length(read(target).decode())
            assert any(abs(length - animation_length(text) * 0.5 ** k) < 1e-6 * length for k in range(10)), (
                "length %s" % length)
            outcomes.append(length)
            left += len(ours_left(d))
            names.update(n for n in ours_left(d) if n != ".s.tscn.dragimation-lock")
            c.inspect(target)
        pattern = re.compile(r"^\.s\.tscn\.\d+-\d+-[0-9a-f]{32}(\.dragimation-tmp\.tscn|-new|-dead)$")
        assert all(pattern.match(n) for n in names), "temp names not PID-START-128 random bits: %s" % names
        # The next run removes what the killed ones left.
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 1.0))
        assert code == 0, err
        assert not ours_left(d), "left behind: %s" % ours_left(d)
        print("    lengths after each kill: %s; leftovers seen: %d, their names %d" % (outcomes, left, len(names)))

    def killed_godot_says_so():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        fake = c.write(os.path.join(d, "godot"), '#!/bin/sh\n[ "$1" = --version ] && exec "%s" --version\n'
                       'echo "ERROR: boom" >&2\nkill -9 $$\n' % GODOT)
        os.chmod(fake, 0o755)
        env = dict(os.environ, GODOT=fake)
        m = c.map(d, 2.0)
        before = snapshot(d)
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", m, env=env)
        assert code != 0 and len(err) == 1, err
        assert "signal 9" in err[0] and "s.tscn" in err[0] and "boom" in err[0], err
        assert snapshot(d) == before, "files changed"

    def ambiguous_name():
        d = c.fresh_dir()
        rel = os.path.relpath(d, project)
        inner = c.write(os.path.join(d, "inner.tscn"), scene(name="a"))
        outer_text = scene(name="a").replace(
            '[ext_resource type="Script"',
            '[ext_resource type="PackedScene" path="res://%s/inner.tscn" id="2_in"]\n[ext_resource type="Script"' % rel
        ).replace('[connection', '[node name="Inst" parent="." instance=ExtResource("2_in")]\n\n[connection')
        outer = c.write(os.path.join(d, "outer.tscn"), outer_text)
        m = c.map(d, 2.0)
        refusal(c, ["retime", outer, "--animation", "a", "--timemap", m], ["Player, Inst/Player", "--player"], d,
                "outer.tscn")
        refusal(c, ["retime", outer, "--animation", "a", "--timemap", m, "--player", "Inst/Player"],
                ["inner.tscn", "retime that file"], d)
        inner_before = read(inner)
        code, out, err = c.run("retime", outer, "--animation", "a", "--timemap", m, "--player", "Player")
        assert code == 0, err
        assert read(inner) == inner_before, "the sub-scene changed"
        assert read(outer).decode().count("instance=ExtResource") == 1, "the instance was flattened"
        assert c.inspect(outer, "a")["length"] == 4.0

    def messages_say_what_is_wrong():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        m = c.map(d, 2.0)
        txt = c.write(os.path.join(d, "notes.txt"), "hello\n")
        broken = c.write(os.path.join(d, "broken.tscn"), scene()[:700])
        orphan = c.write(os.path.join(d, "orphan.tscn"), scene().replace(
            '[ext_resource type="Script"', '[ext_resource type="PackedScene" path="res://nowhere/sub.tscn" id="9"]\n'
            '[ext_resource type="Script"').replace('[connection', '[node name="Inst" parent="." '
                                                   'instance=ExtResource("9")]\n\n[connection'))
        outside = c.write(os.path.join(d, "late.json"), json.dumps(dict(MAP, source=[50.0, 60.0],
                                                                       playback=[0.0, 1.0])))
        tiny = c.write(os.path.join(d, "tiny.json"), json.dumps(dict(MAP, source=[0.0, 2.0], playback=[0.0, 1e-4])))
        notobject = c.write(os.path.join(d, "list.json"), "[1, 2]")
        binary = os.path.join(d, "s.scn")
        script = c.write(os.path.join(project, "to_binary.gd"), 'extends SceneTree\nfunc _initialize() -> void:\n'
                         '\tResourceSaver.save(load("res://%s/s.tscn"), "res://%s/s.scn")\n\tquit()\n'
                         % (os.path.relpath(d, project), os.path.relpath(d, project)))
        subprocess.run([GODOT, "--headless", "--path", project, "-s", "res://to_binary.gd"], capture_output=True,
                       timeout=120)
        os.remove(script)
        assert os.path.exists(binary), "the binary scene was made"
        cases = [
            (["inspect", d], ["is a folder"], os.path.basename(d)),
            (["retime", txt, "--animation", "hop", "--timemap", m], ["not a file Godot opens", ".txt"], "notes.txt"),
            (["retime", broken, "--animation", "hop", "--timemap", m], ["could not be loaded: ", "Parse"],
             "broken.tscn"),
            (["retime", orphan, "--animation", "hop", "--timemap", m], ["res://nowhere/sub.tscn", "missing"],
             "orphan.tscn"),
            (["retime", target, "--animation", "hop", "--timemap", m, "--out", os.path.join(d, "x.png")],
             ["a scene must go to .tscn/.scn"], "x.png"),
            (["retime", target, "--animation", "hop", "--timemap", m, "--out", ""], ["--out needs a file name"], None),
            (["retime", target, "--animation", "hop", "--timemap", outside], ["past the end of 'hop'"], "s.tscn"),
            (["retime", target, "--animation", "hop", "--timemap", notobject], ["not a JSON object"], "list.json"),
            (["retime", binary, "--animation", "hop", "--timemap", m], ["binary", "--out"], "s.scn"),
            (["retime", target, "--animation", "fly", "--timemap", m], ["no animation named 'fly'"], "s.tscn"),
            (["retime", target, "--animation", "hop", "--timemap", tiny], ["which Godot cannot hold"], "s.tscn"),
        ]
        problems = []
        for args, words, name in cases:
            try:
                refusal(c, args, words, d, name)
            except AssertionError as e:
                problems.append("%s: %s" % (" ".join(os.path.basename(a) for a in args[:2]), e))
        assert not problems, "\n".join(problems)
        # A binary scene may be written as a retimed text copy.
        copy = os.path.join(d, "copy.tscn")
        code, out, err = c.run("retime", binary, "--animation", "hop", "--timemap", m, "--out", copy)
        assert code == 0, err
        assert c.inspect(copy)["tracks"][0]["times"] == [0, 1, 2, 3, 4]

    def timing_metadata_line():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        rel = os.path.relpath(target, project)
        script = c.write(os.path.join(project, "meta_check.gd"), '''extends SceneTree
const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
func _initialize() -> void:
	var text := FileAccess.get_file_as_string("res://%s")
	var level: Node = (ResourceLoader.load("res://%s", "", ResourceLoader.CACHE_MODE_IGNORE) as PackedScene).instantiate()
	var clip: Animation = level.get_node("Player").get_animation(&"hop")
	var section: Variant = ResourceText.section_of(clip, "res://%s")
	clip.set_meta("dragimation_timing", {"keys": [1.5, 2.0]})
	var first: DragimationOutcome = ResourceText.retime_section(text, section, clip)
	clip.set_meta("dragimation_timing", {"keys": [3.0]})
	var second: DragimationOutcome = ResourceText.retime_section(first.value, section, clip)
	var missing: DragimationOutcome = ResourceText.retime_section(text, "Nope", clip)
	var f := FileAccess.open("res://%s", FileAccess.WRITE)
	f.store_string(second.value)
	f.close()
	level.free()
	print(JSON.stringify({"section": section, "missing": missing.message, "lines": second.value.count("dragimation_timing")}))
	quit()
''' % (rel, rel, rel, rel))
        p = subprocess.run([GODOT, "--headless", "--path", project, "-s", "res://meta_check.gd"], capture_output=True,
                           text=True, timeout=120)
        os.remove(script)
        got = json.loads([x for x in p.stdout.splitlines() if x.startswith("{")][-1])
        assert got["section"] == "Animation_a", got
        assert got["lines"] == 1, "the property line was added twice: %s" % got
        assert "Nope" in got["missing"], got
        text = read(target).decode()
        assert text == scene().replace('"values": [Vector2(0, 0), Vector2(1, 1), Vector2(2, 2), Vector2(3, 3), '
                                       'Vector2(4, 4)]\n}\n', '"values": [Vector2(0, 0), Vector2(1, 1), Vector2(2, 2), '
                                       'Vector2(3, 3), Vector2(4, 4)]\n}\nmetadata/dragimation_timing = {\n'
                                       '"keys": [3.0]\n}\n'), text
        c.inspect(target)

    def a_second_run_waits():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        lock = os.path.join(d, ".s.tscn.dragimation-lock")
        os.makedirs(lock)
        with open("/proc/self/stat") as f:
            start = f.read().rsplit(")", 1)[1].split()[19]
        c.write(os.path.join(lock, "owner"), "%d %s" % (os.getpid(), start))
        began = time.time()
        p = c.start("retime", target, "--animation", "hop", "--timemap", c.map(d, 2.0))
        time.sleep(3.0)
        assert p.poll() is None, "the run did not wait for the live holder"
        assert read(target) == scene().encode(), "written while another run held the lock"
        os.remove(os.path.join(lock, "owner"))
        os.rmdir(lock)
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
        assert time.time() - began >= 3.0
        assert c.inspect(target)["length"] == 4.0

    def a_held_lock_times_out_clearly():
        d = c.fresh_dir()
        target = c.write(os.path.join(d, "s.tscn"), scene())
        lock = os.path.join(d, ".s.tscn.dragimation-lock")
        os.makedirs(lock)
        with open("/proc/self/stat") as f:
            start = f.read().rsplit(")", 1)[1].split()[19]
        c.write(os.path.join(lock, "owner"), "%d %s" % (os.getpid(), start))
        m = c.map(d, 2.0)
        before = snapshot(d)
        began = time.time()
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", m,
                               env=dict(os.environ, DRAGIMATION_LOCK_WAIT_SECONDS="2"))
        assert code == 1 and len(err) == 1, (code, err)
        assert "another Dragimation run (process %d)" % os.getpid() in err[0] and "s.tscn" in err[0], err
        assert time.time() - began >= 2.0, "gave up before the wait"
        assert snapshot(d) == before, "files changed"

    def relative_paths_are_the_callers():
        d = c.fresh_dir()
        c.write(os.path.join(d, "s.tscn"), scene())
        c.map(d, 2.0, name="m.json")
        code, out, err = c.run("retime", "s.tscn", "--animation", "hop", "--timemap", "m.json", "--out", "o.tscn",
                               cwd=d)
        assert code == 0, err
        assert os.path.exists(os.path.join(d, "o.tscn")), "--out went elsewhere"
        assert c.inspect(os.path.join(d, "o.tscn"))["length"] == 4.0

    def resources_and_odd_names():
        d = c.fresh_dir()
        rel = os.path.relpath(d, project)
        folder = os.path.join(d, "a folder é")
        os.makedirs(folder)
        target = c.write(os.path.join(folder, "my scene.tscn"), scene())
        code, out, err = c.run("retime", target, "--animation", "hop", "--timemap", c.map(d, 2.0))
        assert code == 0, err
        assert c.inspect(target)["length"] == 4.0 and os.path.exists(target + ".bak")
        script = c.write(os.path.join(project, "to_resources.gd"), """extends SceneTree
func _initialize() -> void:
	var scene: Node = load("res://%s/a folder é/my scene.tscn").instantiate()
	var library: AnimationLibrary = scene.get_node("Player").get_animation_library(&"")
	ResourceSaver.save(library.get_animation(&"hop"), "res://%s/hop.tres")
	ResourceSaver.save(library.get_animation(&"hop"), "res://%s/hop.res")
	ResourceSaver.save(library, "res://%s/library.tres")
	scene.free()
	quit()
""" % (rel, rel, rel, rel))
        subprocess.run([GODOT, "--headless", "--path", project, "-s", "res://to_resources.gd"], capture_output=True,
                       timeout=120)
        os.remove(script)
        for name in ("hop.tres", "library.tres"):
            path = os.path.join(d, name)
            before = read(path)
            code, out, err = c.run("retime", path, "--animation", "hop", "--timemap", c.map(d, 0.5))
            assert code == 0, "%s: %s" % (name, err)
            assert read(path + ".bak") == before, name
            assert c.inspect(path)["length"] == 2.0, name
            # The saver leaves out the default length (1.0): a retime may add it.
            old_lines = [x for x in without_timing(before.decode()).splitlines() if not x.startswith("length = ")]
            new_lines = [x for x in without_timing(read(path).decode()).splitlines() if not x.startswith("length = ")]
            assert len(new_lines) == len(old_lines), "%s: %d lines became %d" % (name, len(old_lines), len(new_lines))
            changed = [x for x, y in zip(old_lines, new_lines) if x != y]
            assert all(x.startswith('"times": ') for x in changed), "%s: %s" % (name, changed)
        binary = os.path.join(d, "hop.res")
        refusal(c, ["retime", binary, "--animation", "hop", "--timemap", c.map(d, 0.5)], ["binary", "--out NAME.tres"],
                d, "hop.res")
        copy = os.path.join(d, "copy.tres")
        refusal(c, ["retime", binary, "--animation", "hop", "--timemap", c.map(d, 0.5), "--out", copy + ".tscn"],
                ["an animation resource must go to .tres/.res"], d, "copy.tres.tscn")
        code, out, err = c.run("retime", binary, "--animation", "hop", "--timemap", c.map(d, 0.5), "--out", copy)
        assert code == 0, err
        assert c.inspect(copy)["length"] == 2.0

    for name, fn in [
        ("two_concurrent_runs", concurrent(2)),
        ("eight_concurrent_runs", concurrent(8)),
        ("full_disk_never_loses", full_disk),
        ("backups_are_numbered", backups_are_numbered),
        ("identity_is_byte_identical", identity_is_byte_identical),
        ("only_the_animation_changes", only_the_animation_changes),
        ("out_targets_need_force", out_targets),
        ("symlinks_not_followed", symlinks_not_followed),
        ("stale_leftovers_cleaned", stale_leftovers_cleaned),
        ("killed_runs_leave_whole_files", killed_runs_leave_whole_files),
        ("killed_godot_says_so", killed_godot_says_so),
        ("ambiguous_name_refused", ambiguous_name),
        ("messages_say_what_is_wrong", messages_say_what_is_wrong),
        ("timing_metadata_line", timing_metadata_line),
        ("a_second_run_waits", a_second_run_waits),
        ("a_held_lock_times_out_clearly", a_held_lock_times_out_clearly),
        ("resources_and_odd_names", resources_and_odd_names),
        ("relative_paths_are_the_callers", relative_paths_are_the_callers),
    ]:
        if len(sys.argv) > 1 and name not in sys.argv[1:]:
            continue
        c.case(name, fn)
    shutil.rmtree(project, ignore_errors=True)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
