#!/usr/bin/env python3
"""Makes a throwaway Godot project with the Dragimation addon and copies of
the shared real assets (../shared/data), imported, for tests and benchmarks
that need imported glTF. Nothing from the shared data enters the repository.

    tools/asset_project.py DIR [--with PATH ...]

--with copies more folders or files of this repository into DIR (same
relative path), e.g. tests/runner.
"""
import argparse
import os
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The shared data sits beside the repository (../shared/data), as on the
# developers' machines and in CI; DRAGIMATION_SHARED_DATA may point elsewhere.
SHARED = os.environ.get("DRAGIMATION_SHARED_DATA", os.path.join(os.path.dirname(REPO), "shared", "data"))


def make(root, extra=(), godot=None):
    os.makedirs(root, exist_ok=True)
    with open(os.path.join(root, "project.godot"), "w") as f:
        f.write('config_version=5\n\n[application]\n\nconfig/name="Dragimation asset test"\n')
    ignore = shutil.ignore_patterns("*.import", "*.uid")
    shutil.copytree(os.path.join(REPO, "addons", "dragimation"), os.path.join(root, "addons", "dragimation"),
                    ignore=ignore, dirs_exist_ok=True)
    for rel in extra:
        src = os.path.join(REPO, rel)
        dst = os.path.join(root, rel)
        if os.path.isdir(src):
            shutil.copytree(src, dst, ignore=ignore, dirs_exist_ok=True)
        else:
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            shutil.copy(src, dst)
    if not os.path.isdir(SHARED):
        raise SystemExit("no shared data at %s (set DRAGIMATION_SHARED_DATA to its folder)" % SHARED)
    shutil.copytree(SHARED, os.path.join(root, "data"), ignore=shutil.ignore_patterns("*.md", "*.txt"),
                    dirs_exist_ok=True)
    # The shared copy is read-only; the project's copy must be writable for import.
    for folder, _, files in os.walk(os.path.join(root, "data")):
        os.chmod(folder, 0o755)
        for name in files:
            os.chmod(os.path.join(folder, name), 0o644)
    os.makedirs(os.path.join(root, ".godot"), exist_ok=True)
    with open(os.path.join(root, ".godot", "extension_list.cfg"), "w") as f:
        f.write("res://addons/dragimation/dragimation.gdextension\n")
    godot = godot or os.environ["GODOT"]
    subprocess.run([godot, "--headless", "--path", root, "--import"], capture_output=True, timeout=600)
    return root


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--with", dest="extra", action="append", default=[])
    args = parser.parse_args()
    make(args.dir, args.extra)
    print(args.dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
