#!/usr/bin/env bash
# cpack -G DEB, then: the control file (name, version, runtime Depends: the shared runtime
# libraries (muparser, urdfdom, KDL; SUNDIALS is linked statically, so none of its packages)
# and no -dev package, each an existing Debian package, the very line docs/library.md
# states), lintian without errors, the file list,
# and the package unpacked into a throwaway root (dpkg -x) runs a scenario from another
# directory, with the binary and with the Python module.
# Usage: test_deb.sh BUILD_DIR VERSION [PYTHON PY_SITE_DIR]
set -u
BUILD=$(cd "$1" && pwd)
VERSION=$2
PY=${3:-}
SITE=${4:-}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

(cd "$WORK" && cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$WORK/out") >"$WORK/cpack.log" 2>&1 ||
  { cat "$WORK/cpack.log"; echo "FAIL: cpack"; exit 1; }
deb=$(ls "$WORK"/out/hic-sim_"$VERSION"_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || { ls -R "$WORK/out"; echo "FAIL: no hic-sim_${VERSION}_*.deb"; exit 1; }
echo "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"

dpkg-deb -I "$deb" >"$WORK/info" || fail "dpkg-deb -I"
cat "$WORK/info"
[ "$(dpkg-deb -f "$deb" Package)" = hic-sim ] || fail "Package is not hic-sim"
[ "$(dpkg-deb -f "$deb" Version)" = "$VERSION" ] || fail "Version is not $VERSION"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libmuparser liborocos-kdl libstdc++6 libnlopt0; do  # libnlopt0: dlopen, named by hand
  echo "$depends" | grep -q "$lib" || fail "Depends lacks $lib: $depends"
done
echo "$depends" | grep -q "libsundials" && fail "Depends names SUNDIALS, linked statically: $depends"
if [ -n "$PY" ]; then
  echo "$depends" | grep -q "python3-numpy" || fail "Depends lacks python3-numpy: $depends"
fi
echo "$depends" | tr ',|' '\n\n' | grep -q -- '-dev\b' && fail "Depends names a -dev package: $depends"
# Every package named in Depends exists (this machine has them: they are what it runs with).
for pkg in $(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g' | sort -u); do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
    fail "Depends names $pkg, which is not an installed Debian package here"
done

# docs/library.md states the Depends of the package built here (Debian 12, amd64): the same.
SRC=$(cd "$(dirname "$0")/../.." && pwd)
documented=$(grep -m1 '^Depends: ' "$SRC/docs/library.md" | sed 's/^Depends: //')
[ "$documented" = "$depends" ] ||
  fail "docs/library.md's Depends line is not the built package's; it is now:
Depends: $depends"

# lintian: no errors (warnings are listed; packaging/lintian-overrides says why a tag is
# overridden).
if command -v lintian >/dev/null; then
  lintian --tag-display-limit 0 "$deb" >"$WORK/lintian" 2>&1
  cat "$WORK/lintian"
  grep -q '^E: ' "$WORK/lintian" && fail "lintian reports errors: $(grep '^E: ' "$WORK/lintian")"
else
  echo "SKIP lintian: not installed (Debian lintian, scripts/install-deps.sh)"
fi

dpkg-deb -c "$deb" | awk '{print $NF}' >"$WORK/files"
for f in ./usr/bin/hic-sim ./usr/share/hic-sim/scenarios/peg_in_hole.json \
         ./usr/share/hic-sim/schemas/scenario.schema.json ./usr/lib/cmake/hicsim/hicsimConfig.cmake \
         ./usr/include/hicsim/engine/simulation.h; do
  grep -qx -- "$f" "$WORK/files" || fail "not in the package: $f"
done
if [ -n "$PY" ]; then
  grep -q "^\./usr/$SITE/hicsim/_core\..*so$" "$WORK/files" || fail "no ./usr/$SITE/hicsim/_core*.so"
  grep -qx "./usr/$SITE/hicsim/__init__.py" "$WORK/files" || fail "no ./usr/$SITE/hicsim/__init__.py"
fi
for f in ./usr/share/doc/hic-sim/copyright ./usr/share/doc/hic-sim/changelog.gz \
         ./usr/share/lintian/overrides/hic-sim ./usr/share/hic-sim/models/rp_arm.urdf \
         ./usr/share/hic-sim/models/puma560.urdf ./usr/share/doc/hic-sim/python.md; do
  grep -qx -- "$f" "$WORK/files" || fail "not in the package: $f"
done
grep -v '^\./usr/' "$WORK/files" | grep -qv '^\./$' && fail "files outside /usr: $(grep -v '^\./usr/' "$WORK/files")"

# A throwaway root: unpack, run from an unrelated directory.
ROOT=$WORK/root
dpkg -x "$deb" "$ROOT" || fail "dpkg -x"
mkdir -p "$WORK/elsewhere"
(cd "$WORK/elsewhere" && "$ROOT/usr/bin/hic-sim" run "$ROOT/usr/share/hic-sim/scenarios/fig5_resistive_position.json" \
  -o fig5.csv >run.log 2>&1) || fail "unpacked hic-sim run: $(cat "$WORK/elsewhere/run.log")"
(cd "$WORK/elsewhere" && "$ROOT/usr/bin/hic-sim" run --no-trace >default.log 2>&1) ||
  fail "unpacked hic-sim run (built-in scenario): $(cat "$WORK/elsewhere/default.log")"
if [ -n "$PY" ]; then
  (cd "$WORK/elsewhere" && PYTHONPATH="$ROOT/usr/$SITE" "$PY" -c "
import hicsim
assert hicsim.__file__.startswith('$ROOT'), hicsim.__file__
print(hicsim.run(hicsim.Scenario.load('$ROOT/usr/share/hic-sim/scenarios/fig5_resistive_position.json')).outcome)
" >py.log 2>&1) || fail "unpacked Python module: $(cat "$WORK/elsewhere/py.log")"
  grep -qx completed "$WORK/elsewhere/py.log" || fail "unpacked Python module: $(cat "$WORK/elsewhere/py.log")"
fi

[ "$failures" -eq 0 ] && echo "PASS deb" || echo "FAILED: $failures"
[ "$failures" -eq 0 ]
