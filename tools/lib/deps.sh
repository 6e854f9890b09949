# shellcheck shell=bash
# Installs what tools/dev needs, idempotently. Sourced by tools/dev.

VENV="$REPO/.venv"
PY_REQUIREMENTS="scons==4.* gdtoolkit==4.5.*"
APT_UPDATED=0

# Installs the Debian packages given that are not installed yet.
ensure_apt() {
	local missing=() p
	for p in "$@"; do
		dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
	done
	[ ${#missing[@]} -eq 0 ] && return
	if [ "$(id -u)" -ne 0 ]; then
		echo "dragimation: missing Debian packages: ${missing[*]} (install them, or run as root)" >&2
		exit 1
	fi
	echo "dragimation: installing ${missing[*]}" >&2
	if [ "$APT_UPDATED" -eq 0 ]; then
		apt-get update -qq >&2
		APT_UPDATED=1
	fi
	DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

# Makes the project venv with SCons and gdtoolkit and puts it first on PATH.
ensure_venv() {
	local stamp="$VENV/.dragimation-requirements"
	if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$PY_REQUIREMENTS" ]; then
		echo "dragimation: preparing $VENV (SCons, gdtoolkit)" >&2
		python3 -m venv "$VENV"
		# shellcheck disable=SC2086
		"$VENV/bin/pip" install -q $PY_REQUIREMENTS >&2
		printf '%s' "$PY_REQUIREMENTS" >"$stamp"
	fi
	PATH="$VENV/bin:$PATH"
	export PATH
}

ensure_build_deps() {
	ensure_apt g++ googletest libgtest-dev clang libclang-rt-14-dev
	ensure_venv
	ensure_godot
}

ensure_lint_deps() {
	ensure_apt clang-format
	ensure_venv
}
