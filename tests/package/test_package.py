#!/usr/bin/env python3
"""Install test of the addon zip (tools/dev package), as a Godot user would:
unzip it into a fresh empty project, open the editor headless with the plugin
enabled, and run one retime through the installed copy. No error lines
allowed. Also checks the Windows DLL. Closes with "N passed, N failed"."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GODOT = os.environ["GODOT"]
sys.path.insert(0, os.path.join(REPO, "tools"))
import test_checks  # noqa: E402  (a sibling tool, found through the path above)
ERROR_LINE = re.compile(r"^(ERROR|SCRIPT ERROR|USER ERROR|WARNING: .*GDExtension)|handle_crash|Program crashed", re.M)

RETIME_SCRIPT = """extends SceneTree

func _initialize() -> void:
	var animation := Animation.new()
	animation.length = 2.0
	var track := animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Node:position:x")
	for i in 5:
		animation.track_insert_key(track, 0.5 * i, float(i))
	var map := DragimationTimeMap.new()
	map.add(0.0, 10.0)
	map.add(1.0, 10.5)
	map.add(2.0, 12.5)
	map.finalize(0.0, 2.0, 1.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	var times := []
	for k in animation.track_get_key_count(track):
		times.append(animation.track_get_key_time(track, k))
	print("RETIMED ", result.is_ok(), " ", times, " ", result.message)
	quit(0 if result.is_ok() else 1)
"""


def godot(project, *args):
    p = subprocess.run([GODOT, "--headless", "--path", project, *args], capture_output=True, text=True,
                       timeout=300)
    return p.returncode, p.stdout + p.stderr


def main():
    c = test_checks.Checks("package")
    built = subprocess.run([os.path.join(REPO, "tools", "dev"), "package"], capture_output=True, text=True)
    zip_path = os.path.join(REPO, built.stdout.strip().splitlines()[-1]) if built.returncode == 0 else ""
    project = tempfile.mkdtemp(prefix="dragimation-install-")

    def builds():
        assert built.returncode == 0, built.stderr[-2000:]
        assert os.path.exists(zip_path), zip_path

    def holds_exactly_the_addon():
        names = zipfile.ZipFile(zip_path).namelist()
        outside = [n for n in names if not n.startswith("addons/dragimation/") and n != "addons/"]
        assert not outside, "outside the addon: %s" % outside
        for needed in ["plugin.cfg", "plugin.gd", "dragimation.gdextension", "LICENSE", "README.md",
                       "bin/libdragimation.linux.template_release.x86_64.so",
                       "bin/libdragimation.windows.template_release.x86_64.dll",
                       "retime/dragimation_retimer.gd", "icons/dragimation.svg"]:
            assert "addons/dragimation/" + needed in names, "missing " + needed
        assert not [n for n in names if "template_debug" in n], "debug libraries are not shipped"
        version = re.search(r'version="([^"]+)"', open(os.path.join(REPO, "addons/dragimation/plugin.cfg")).read())
        assert zip_path.endswith("dragimation-%s.zip" % version.group(1)), zip_path

    def windows_dll_is_self_contained():
        dll = os.path.join(REPO, "addons/dragimation/bin/libdragimation.windows.template_release.x86_64.dll")
        out = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", dll], capture_output=True, text=True).stdout
        assert re.search(r"\] dragimation_library_init\b", out), "the entry symbol is exported"
        dlls = sorted(set(re.findall(r"DLL Name: (\S+)", out)))
        allowed = {"KERNEL32.dll", "msvcrt.dll", "USER32.dll", "ADVAPI32.dll"}
        assert set(dlls) <= allowed, "depends on %s" % dlls

    def installs_into_a_fresh_project():
        with open(os.path.join(project, "project.godot"), "w") as f:
            f.write('config_version=5\n\n[application]\n\nconfig/name="Fresh"\n\n'
                    '[editor_plugins]\n\nenabled=PackedStringArray("res://addons/dragimation/plugin.cfg")\n')
        zipfile.ZipFile(zip_path).extractall(project)
        for name in zipfile.ZipFile(zip_path).namelist():
            if name.endswith((".so", ".dll")):
                os.chmod(os.path.join(project, name), 0o755)
        # First open: the editor scans, loads the extension and the plugin.
        code, out = godot(project, "--editor", "--quit-after", "300")
        errors = ERROR_LINE.findall(out)
        assert code == 0 and not errors, "editor exit %d, errors:\n%s" % (code, "\n".join(
            line for line in out.splitlines() if ERROR_LINE.search(line))[:3000])

    def retimes_through_the_installed_copy():
        with open(os.path.join(project, "retime_check.gd"), "w") as f:
            f.write(RETIME_SCRIPT)
        code, out = godot(project, "-s", "res://retime_check.gd")
        assert code == 0, out[-2000:]
        assert "RETIMED true [0.0, 0.25, 0.5, 1.5, 2.5]" in out, out[-2000:]
        bad = [line for line in out.splitlines() if ERROR_LINE.search(line)]
        assert not bad, "\n".join(bad)

    for name, fn in [
        ("builds", builds),
        ("holds_exactly_the_addon", holds_exactly_the_addon),
        ("windows_dll_is_self_contained", windows_dll_is_self_contained),
        ("installs_into_a_fresh_project", installs_into_a_fresh_project),
        ("retimes_through_the_installed_copy", retimes_through_the_installed_copy),
    ]:
        if name != "builds" and not zip_path:
            c.skip_as_failed(name, "no package was built")
            continue
        c.case(name, fn)
    shutil.rmtree(project, ignore_errors=True)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
