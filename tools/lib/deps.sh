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

# The cross compiler every shipped library is built with (site_scons/
# toolchains.py): Zig, from PyPI's ziglang wheel, pinned. One copy per
# machine under the cache, shared by every clone; so is Zig's own cache,
# where it keeps the C++ runtime it builds once per target.
ZIG_VERSION="0.15.2"

ensure_zig() {
	local home="$DRAGI_CACHE/zig-$ZIG_VERSION"
	if [ ! -f "$home/.dragimation-complete" ]; then
		mkdir -p "$DRAGI_CACHE"
		exec 8>"$DRAGI_CACHE/zig.lock"
		flock 8
		if [ ! -f "$home/.dragimation-complete" ]; then
			echo "dragimation: installing Zig $ZIG_VERSION into $home (first run only)" >&2
			rm -rf "$home"
			python3 -m venv "$home" && "$home/bin/pip" install -q "ziglang==$ZIG_VERSION" >&2 || {
				echo "dragimation: installing ziglang==$ZIG_VERSION from PyPI failed" >&2
				exit 1
			}
			touch "$home/.dragimation-complete"
		fi
		flock -u 8
		exec 8>&-
	fi
	ZIG=$("$home/bin/python" -c 'import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), "zig"))')
	ZIG_GLOBAL_CACHE_DIR="$DRAGI_CACHE/zig-cache"
	ZIG_LOCAL_CACHE_DIR="$ZIG_GLOBAL_CACHE_DIR"
	export ZIG ZIG_GLOBAL_CACHE_DIR ZIG_LOCAL_CACHE_DIR
}

# What tools/dev package builds with: Zig, MinGW-w64 for Windows x86_64,
# LLVM's lipo to join the macOS slices and strip for Zig's Linux libraries.
ensure_package_deps() {
	ensure_build_deps
	ensure_apt g++-mingw-w64-x86-64-posix llvm-14 zip
	ensure_zig
	LIPO=/usr/bin/llvm-lipo-14
	LLVM_STRIP=/usr/bin/llvm-strip-14
	export LIPO LLVM_STRIP
}

# Prints why Debian packages cannot be had here and returns 0, or returns 1
# when each is installed or can be: this is an x86_64 Debian (the packages
# run x86_64 code) and either they are installed or we are root, who may
# install them. A step that needs them is skipped only in the first case;
# an install that then fails is a failure like any other.
apt_unavailable() {
	local p missing=()
	if [ "$(uname -m)" != x86_64 ] || ! command -v dpkg-query >/dev/null 2>&1; then
		echo "needs an x86_64 Debian host (this is $(uname -m)$(command -v dpkg-query >/dev/null 2>&1 || echo ' without dpkg'))"
		return 0
	fi
	for p in "$@"; do
		dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
	done
	[ ${#missing[@]} -eq 0 ] && return 1
	if [ "$(id -u)" -ne 0 ]; then
		echo "needs ${missing[*]} (not installed; installing needs root: apt-get install ${missing[*]})"
		return 0
	fi
	return 1
}

# Linux arm64 programs run here under qemu-user, with Debian's arm64 C
# library as their root.
QEMU_ARM64=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
QEMU_PACKAGES=(qemu-user libc6-arm64-cross)

# Windows x86_64 programs run here under Debian's Wine, in a prefix of our
# own made once per machine (wineboot takes half a minute).
WINE_PACKAGES=(wine64)

ensure_wine() {
	ensure_apt "${WINE_PACKAGES[@]}"
	WINE_PREFIX="$DRAGI_CACHE/wine-prefix"
	local wine
	wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
	WINE=(env WINEPREFIX="$WINE_PREFIX" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml=" DISPLAY= "$wine")
	if [ ! -f "$WINE_PREFIX/.dragimation-complete" ]; then
		mkdir -p "$DRAGI_CACHE"
		exec 7>"$DRAGI_CACHE/wine.lock"
		flock 7
		if [ ! -f "$WINE_PREFIX/.dragimation-complete" ]; then
			echo "dragimation: making the Wine prefix $WINE_PREFIX (first run only)" >&2
			rm -rf "$WINE_PREFIX"
			"${WINE[@]}" wineboot --init >"$DRAGI_CACHE/wineboot.log" 2>&1 || {
				echo "dragimation: wineboot failed; see $DRAGI_CACHE/wineboot.log" >&2
				exit 1
			}
			touch "$WINE_PREFIX/.dragimation-complete"
		fi
		flock -u 7
		exec 7>&-
	fi
}

ensure_lint_deps() {
	ensure_apt clang-format
	ensure_venv
}
