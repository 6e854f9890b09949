#!/usr/bin/env python3
"""Install test of the addon zip (tools/dev package), as a Godot user would:
unzip it into a fresh empty project, open the editor headless with the plugin
enabled, and run one retime through the installed copy. No error lines
allowed. Also reads every library of the zip (library_checks.py: format,
architectures, entry symbol, linked libraries, macOS code signatures) and
resolves the zip's .gdextension for every platform Godot 4.6's editor runs
on, as Godot does (gdextension_resolution.py), checked against the real
Godot here. Closes with "N passed, N failed"."""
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
import code_signature  # noqa: E402
import gdextension_resolution as resolution  # noqa: E402
import library_checks  # noqa: E402
import macho_file  # noqa: E402
BIN = "addons/dragimation/bin/"
# What the zip ships for each platform: (OS, arch) -> library, and how each
# is checked.
LIBRARIES = {
    ("linux", "x86_64"): "libdragimation.linux.template_release.x86_64.so",
    ("linux", "arm64"): "libdragimation.linux.template_release.arm64.so",
    ("windows", "x86_64"): "libdragimation.windows.template_release.x86_64.dll",
    ("windows", "arm64"): "libdragimation.windows.template_release.arm64.dll",
    ("macos", "x86_64"): "libdragimation.macos.template_release.universal.dylib",
    ("macos", "arm64"): "libdragimation.macos.template_release.universal.dylib",
}
# The editors of Godot 4.6 the binding is not built for: 32-bit builds, whose
# builtin types have other sizes than the 64-bit ones the binding assumes.
UNSUPPORTED = {("linux", "x86_32"), ("linux", "arm32"), ("windows", "x86_32")}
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
                       "retime/dragimation_retimer.gd", "icons/dragimation.svg"] + [
                           "bin/" + lib for lib in sorted(set(LIBRARIES.values()))]:
            assert "addons/dragimation/" + needed in names, "missing " + needed
        assert not [n for n in names if "template_debug" in n], "debug libraries are not shipped"
        libraries = sorted(n[len("addons/dragimation/"):] for n in names if n.startswith("addons/dragimation/bin/")
                           and not n.endswith("/"))
        assert libraries == sorted("bin/" + lib for lib in set(LIBRARIES.values())), "bin/ holds %s" % libraries
        version = re.search(r'version="([^"]+)"', open(os.path.join(REPO, "addons/dragimation/plugin.cfg")).read())
        assert zip_path.endswith("dragimation-%s.zip" % version.group(1)), zip_path

    unpacked = tempfile.mkdtemp(prefix="dragimation-zip-")

    def library(name):
        return os.path.join(unpacked, BIN, name)

    def each_library(check, name, *args):
        def run():
            zipfile.ZipFile(zip_path).extract(BIN + name, unpacked)
            check(library(name), *args)
        return run

    def a_changed_page_breaks_the_signature():
        # The signature check must see a change anywhere it covers: change
        # one byte of the arm64 slice's code, and it must fail on that page.
        universal = LIBRARIES[("macos", "arm64")]
        zipfile.ZipFile(zip_path).extract(BIN + universal, unpacked)
        arm64 = [s for s in macho_file.read(library(universal)) if s.cpu == "arm64"][0]
        image = bytearray(arm64.bytes())
        code_signature.verify(bytes(image), arm64.signature)
        image[0x4000 + 123] ^= 0x01
        try:
            code_signature.verify(bytes(image), arm64.signature)
        except code_signature.SignatureError as e:
            assert "page 1 " in str(e), e
        else:
            raise AssertionError("a changed byte went unnoticed")

    def shipped_gdextension():
        zipfile.ZipFile(zip_path).extract("addons/dragimation/dragimation.gdextension", unpacked)
        return resolution.read_libraries(os.path.join(unpacked, "addons/dragimation/dragimation.gdextension"))

    def every_editor_platform_resolves():
        libraries = shipped_gdextension()
        problems = []
        for os_tag, arch in resolution.EDITOR_PLATFORMS:
            for build in resolution.BUILDS:
                chosen = resolution.pick(libraries, resolution.running_features(os_tag, arch, build).__contains__)
                want = LIBRARIES.get((os_tag, arch))
                got = chosen[1].rsplit("/", 1)[-1] if chosen else None
                if (os_tag, arch) in UNSUPPORTED:
                    # Godot then says no library fits instead of loading one for another machine.
                    if chosen is not None:
                        problems.append("%s.%s %s would load %s" % (os_tag, arch, build, got))
                elif got != want or not chosen[1].startswith("res://" + BIN):
                    problems.append("%s.%s %s loads %s, not %s" % (os_tag, arch, build, chosen and chosen[1], want))
                # A double-precision Godot reads vectors as doubles: it must
                # find no library rather than one built for floats.
                double = resolution.pick(
                    libraries, resolution.running_features(os_tag, arch, build, "double").__contains__)
                if double is not None:
                    problems.append("a double-precision %s.%s %s would load %s" % (os_tag, arch, build, double[1]))
        assert not problems, "\n".join(problems)

    def every_export_takes_its_library():
        libraries = shipped_gdextension()
        problems = []
        for os_tag, archs in resolution.EXPORT_ARCHITECTURES.items():
            for preset in archs:
                for debug in (True, False):
                    found, missing = resolution.exported(libraries, os_tag, preset, debug)
                    label = "%s %s %s export" % (os_tag, preset, "debug" if debug else "release")
                    wanted = ["x86_64", "arm64"] if preset == "universal" else [preset]
                    for arch in wanted:
                        if (os_tag, arch) in UNSUPPORTED:
                            if arch in found:
                                problems.append("%s takes %s" % (label, found[arch][1]))
                        elif arch not in found or not found[arch][1].endswith("/" + LIBRARIES[(os_tag, arch)]):
                            problems.append("%s takes %s for %s" % (label, found.get(arch), arch))
                    warned = [a for a in missing if (os_tag, a) not in UNSUPPORTED]
                    if warned:
                        problems.append("%s warns it has no library for %s" % (label, warned))
        assert not problems, "\n".join(problems)

    def resolution_is_godots():
        # The real Godot here loads a .gdextension whose every key names a
        # file that is no library; the file it says it cannot open is the
        # one it chose, which must be the one the resolver chose.
        probe = tempfile.mkdtemp(prefix="dragimation-probe-")
        with open(os.path.join(probe, "project.godot"), "w") as f:
            f.write('config_version=5\n\n[application]\n\nconfig/name="Probe"\n')
        keys = [k for k, _ in shipped_gdextension()] + [
            "linux", "linux.x86_64", "x86_64.debug.linux", "linux.release.x86_64", "linux.editor.x86_64.debug",
            "debug.x86_64.editor.linux", "linux.template.x86_64.debug", "macos.universal.debug.editor.pc",
            "linux.editor.x86_64.debug.double", "linux.debug.x86_64.editor.pc.double",
            "linux.editor.x86_64.debug.single"]
        with open(os.path.join(probe, "probe.gdextension"), "w") as f:
            f.write('[configuration]\n\nentry_symbol = "probe_init"\ncompatibility_minimum = "4.6"\n\n[libraries]\n\n')
            for i, key in enumerate(keys):
                f.write('%s = "res://probe_%d.so"\n' % (key, i))
                with open(os.path.join(probe, "probe_%d.so" % i), "w") as lib:
                    lib.write("not a library\n")
        with open(os.path.join(probe, "probe.gd"), "w") as f:
            f.write("extends SceneTree\n\nfunc _initialize() -> void:\n"
                    '\tprint("PROBE ", GDExtensionManager.load_extension("res://probe.gdextension"))\n\tquit(0)\n')
        _code, out = godot(probe, "-s", "res://probe.gd")
        shutil.rmtree(probe, ignore_errors=True)
        tried = re.findall(r"probe_(\d+)\.so", out)
        assert tried, "Godot named no library it tried:\n" + out[-1500:]
        libraries = [(k, "res://probe_%d.so" % i) for i, k in enumerate(keys)]
        mine = resolution.pick(libraries, resolution.running_features("linux", "x86_64", "editor_run").__contains__)
        assert keys[int(tried[0])] == mine[0], "Godot chose %s, the resolver %s" % (keys[int(tried[0])], mine[0])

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
        ("library_linux_x86_64", each_library(library_checks.check_elf, LIBRARIES[("linux", "x86_64")], "x86_64")),
        ("library_linux_arm64", each_library(library_checks.check_elf, LIBRARIES[("linux", "arm64")], "arm64")),
        ("library_windows_x86_64", each_library(library_checks.check_pe, LIBRARIES[("windows", "x86_64")], "x86_64")),
        ("library_windows_arm64", each_library(library_checks.check_pe, LIBRARIES[("windows", "arm64")], "arm64")),
        ("library_macos_universal",
         each_library(library_checks.check_macho, LIBRARIES[("macos", "arm64")], ["arm64", "x86_64"])),
        ("a_changed_page_breaks_the_signature", a_changed_page_breaks_the_signature),
        ("every_editor_platform_resolves", every_editor_platform_resolves),
        ("every_export_takes_its_library", every_export_takes_its_library),
        ("resolution_is_godots", resolution_is_godots),
        ("installs_into_a_fresh_project", installs_into_a_fresh_project),
        ("retimes_through_the_installed_copy", retimes_through_the_installed_copy),
    ]:
        if name != "builds" and not zip_path:
            c.skip_as_failed(name, "no package was built")
            continue
        c.case(name, fn)
    shutil.rmtree(project, ignore_errors=True)
    shutil.rmtree(unpacked, ignore_errors=True)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
