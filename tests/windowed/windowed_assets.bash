# shellcheck shell=bash
# Makes the throwaway asset project the real-content windowed checks open:
# the addon, the shared data imported (tools/asset_project.py), the windowed
# driver and what it preloads, the test-only plugin that starts it; the 2D
# platformer's level/ and player/ moved to the paths its scenes name. Sets WINDOWED_PROJECT. Needs GODOT and REPO.
windowed_asset_project() {
	WINDOWED_PROJECT=$(mktemp -d)
	python3 "$REPO/tools/asset_project.py" "$WINDOWED_PROJECT" --with tests/windowed --with tests/support/target_timing.gd --with tests/support/default_settings.gd \
		--with tests/editor/dock/track_list_probe.gd --with tests/runner/editor_plugin >/dev/null
	printf '\n[editor_plugins]\n\nenabled=PackedStringArray("res://addons/dragimation/plugin.cfg", "res://tests/runner/editor_plugin/plugin.cfg")\n' \
		>>"$WINDOWED_PROJECT/project.godot"
	local platformer="$WINDOWED_PROJECT/data/godot/2d_platformer"
	mv "$platformer/level" "$platformer/player" "$WINDOWED_PROJECT/"
	# The shared data ships the coin scene without the demo's script; the
	# editor will not open a scene whose script is missing, so a stand-in of
	# our own takes its place (the check times the animation, not the script).
	printf 'extends Area2D\n' >"$WINDOWED_PROJECT/level/coin.gd"
	# An animator's scene with the imported Fox in it, children editable.
	cat >"$WINDOWED_PROJECT/fox_stage.tscn" <<'TSCN'
[gd_scene load_steps=2 format=3]

[ext_resource type="PackedScene" path="res://data/gltf/Fox/Fox.glb" id="1"]

[node name="FoxStage" type="Node3D"]

[node name="Fox" parent="." instance=ExtResource("1")]

[editable path="Fox"]
TSCN
	"$GODOT" --headless --path "$WINDOWED_PROJECT" --import >/dev/null 2>&1 || true
	export WINDOWED_PROJECT
}
