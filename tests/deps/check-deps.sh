#!/usr/bin/env bash
# Checks scripts/deps.sh against what a configured and built tree really used.
#   tests/deps/check-deps.sh SOURCE_DIR BUILD_DIR
# Collects the system files the build used:
#   - the CMake package config files found (the <Pkg>_DIR entries of CMakeCache.txt),
#   - the pkg-config modules that pkg_check_modules() found (their .pc files),
#   - the libraries given to the linker by path (build.ninja) and the programs
#     configure found (FILEPATH entries of the cache),
#   - every header the compiler read (ninja -t deps),
#   - the shared libraries the built executables load (ldd),
# maps each to its Debian package (dpkg -S) and fails when a package is neither
# listed by scripts/deps.sh nor pulled in by a Depends of a listed package.
# The build's files are checked against the base list (what ./scripts/run.sh
# installs); the programs that configure found, against the base and the test
# list together. Exits 77 (skipped) where there is no dpkg.
set -euo pipefail

src=$(realpath "${1:?usage: $0 SOURCE_DIR BUILD_DIR}")
build=$(realpath "${2:?usage: $0 SOURCE_DIR BUILD_DIR}")
cache=$build/CMakeCache.txt
[[ -f $cache ]] || { echo "deps: no $cache: configure first" >&2; exit 1; }
[[ -f $build/build.ninja ]] || { echo "deps: $build is not a Ninja build (the presets make one)" >&2; exit 1; }
for tool in dpkg apt-cache; do
  command -v "$tool" >/dev/null || { echo "deps: $tool not found: not a Debian system, skipped"; exit 77; }
done
for tool in ninja ldd readelf; do
  command -v "$tool" >/dev/null || { echo "deps: $tool not found" >&2; exit 1; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One line per used file: CLASS<TAB>PATH, CLASS being "build" or "program".
used=$work/used
: >"$used"

# CMake packages found in config mode: every *.cmake file in each <Pkg>_DIR,
# each package's own <Pkg>Config.cmake first (so a message names that one).
sed -n 's/^[A-Za-z0-9_.+-]*_DIR:PATH=//p' "$cache" | while IFS= read -r dir; do
  [[ -d $dir ]] && compgen -G "$dir/*[Cc]onfig.cmake" >/dev/null && echo "$dir" || true
done >"$work/config-dirs"
while IFS= read -r dir; do
  name=$(basename "$dir")
  for f in "$dir/${name}Config.cmake" "$dir/${name,,}-config.cmake"; do
    [[ -f $f ]] && printf 'build\t%s\n' "$f"
  done
done <"$work/config-dirs" >>"$used"
while IFS= read -r dir; do
  for f in "$dir"/*.cmake; do printf 'build\t%s\n' "$f"; done
done <"$work/config-dirs" >>"$used"

# pkg-config modules: the arguments of each pkg_check_modules() call, less its keywords.
pkgconfig=$(sed -n 's/^PKG_CONFIG_EXECUTABLE:FILEPATH=//p' "$cache")
sed -n 's/^__pkg_config_arguments_[A-Za-z0-9_]*:INTERNAL=//p' "$cache" | tr ';' '\n' |
  grep -Ev '^(REQUIRED|QUIET|IMPORTED_TARGET|GLOBAL|NO_CMAKE_PATH|NO_CMAKE_ENVIRONMENT_PATH)?$' |
  sed 's/[<>=].*//' | sort -u | while IFS= read -r module; do
    [[ -x $pkgconfig ]] || { echo "deps: pkg-config not found for module $module" >&2; exit 1; }
    # The module and every module it requires, each by its own .pc file.
    for m in "$module" $("$pkgconfig" --print-requires --print-requires-private "$module" | awk '{print $1}'); do
      dir=$("$pkgconfig" --variable=pcfiledir "$m")
      printf 'build\t%s\n' "$dir/$m.pc"
    done
  done >>"$used"

# Programs configure found (compiler, ninja, pkg-config, the validators).
sed -n 's/^[^/#]*:FILEPATH=\(\/.*\)$/\1/p' "$cache" | sort -u | while IFS= read -r f; do
  [[ -f $f && -x $f ]] && printf 'program\t%s\n' "$f" || true
done >>"$used"

# Libraries given to the linker by path (libBullet*.so, libQt6*.so, libGL*.so).
cat "$build"/build.ninja "$build"/CMakeFiles/*.ninja 2>/dev/null |
  awk '/^ *LINK_LIBRARIES = / { for (i = 3; i <= NF; i++) if ($i ~ /^\//) print "build\t" $i }' >>"$used"

# Headers: every dependency ninja recorded that lies outside the source and build trees.
(cd "$build" && ninja -t deps) | awk -v src="$src/" -v bld="$build/" '
  /^    \// { f = substr($0, 5)
              if (index(f, src) != 1 && index(f, bld) != 1 && !(f in seen)) { seen[f]; print "build\t" f } }' >>"$used"

# Shared libraries of every executable the build made (not CMake's probes, not
# the packaging tests' copies). Executables that need the same libraries load
# the same ones, so ldd runs once for each distinct DT_NEEDED list.
find "$build" \( -name CMakeFiles -o -name _CPack_Packages -o -path "$build/tests/packaging/work" \) -prune \
     -o -type f -perm -u+x -print | while IFS= read -r exe; do
  [[ $(head -c 4 "$exe" | od -An -c | tr -d ' ') == 177ELF ]] || continue
  printf '%s\t%s\n' "$(readelf -d "$exe" 2>/dev/null | awk '/\(NEEDED\)/ { printf "%s ", $NF }')" "$exe"
done | awk -F'\t' '!seen[$1]++ { print $2 }' | while IFS= read -r exe; do
  ldd "$exe" 2>/dev/null | awk '/=> \// { print $3 } /^\t\// { print $1 }' || true  # static: none
done | sort -u | sed 's/^/build\t/' >>"$used"

awk '!seen[$0]++' "$used" >"$used.unique" && mv "$used.unique" "$used"

# Candidate names of each file under merged /usr: as given, normalised,
# resolved, and each with /usr stripped or prefixed. dpkg knows a file by one of them.
cut -f2 "$used" >"$work/paths"
xargs -d '\n' -a "$work/paths" realpath -s -m -- >"$work/lexical"
xargs -d '\n' -a "$work/paths" realpath -m -- >"$work/physical"
paste "$work/paths" "$work/lexical" "$work/physical" | awk -F'\t' '
  function alt(p) { return (p ~ /^\/usr\//) ? substr(p, 5) : "/usr" p }
  { print $1 "\t" $1; print $1 "\t" $2; print $1 "\t" $3
    print $1 "\t" alt($2); print $1 "\t" alt($3) }' >"$work/candidates"
cut -f2 "$work/candidates" | sort -u >"$work/candidate-paths"

# One dpkg -S for all of them (split only where the command line would be too long).
xargs -d '\n' -a "$work/candidate-paths" dpkg -S -- 2>/dev/null |
  awk '!/^diversion by/ { i = index($0, ": "); if (i) print substr($0, i + 2) "\t" substr($0, 1, i - 1) }' \
  >"$work/owners" || true

# What deps.sh installs, closed over Depends (not Recommends): one
# apt-cache depends --recurse over the base and test lists together, then the
# part of its graph reachable from the base list alone and from both. A virtual
# package's providers (its indented lines) count as its dependencies.
mapfile -t base < <("$src/scripts/deps.sh" --list)
mapfile -t all < <("$src/scripts/deps.sh" --list --test)
apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
  --no-replaces --no-enhances "${all[@]}" 2>/dev/null >"$work/graph" || true
printf '%s\n' "${base[@]}" >"$work/base-roots"
printf '%s\n' "${all[@]}" >"$work/all-roots"
closure() {
  awk -v rootsf="$1" '
    function name(s) { gsub(/[<>|]/, "", s); sub(/:.*/, "", s); return s }
    /^[^ ]/ { cur = name($1); node[cur]; next }
    /^ *\|?(Pre)?Depends: / { d = name($2); edge[cur] = edge[cur] " " d; node[d]; next }
    /^    [^ ]/ { edge[cur] = edge[cur] " " name($1) }
    END {
      while ((getline r < rootsf) > 0) if (r in node && !(r in seen)) { seen[r]; queue[++n] = r }
      for (i = 1; i <= n; i++) {
        m = split(edge[queue[i]], ds, " ")
        for (j = 1; j <= m; j++) if (!(ds[j] in seen)) { seen[ds[j]]; queue[++n] = ds[j] }
      }
      for (p in seen) print p
    }' "$work/graph"
}
closure "$work/base-roots" >"$work/base"
closure "$work/all-roots" >"$work/all"
[[ -s $work/base ]] || { echo "deps: apt-cache depends found none of: ${base[*]}" >&2; exit 1; }

# For each used file: the owner of its first candidate that dpkg knows; a file
# is covered when any of that path's owners is in the closure of its class.
awk -F'\t' -v basef="$work/base" -v allf="$work/all" -v usedf="$used" -v ownf="$work/owners" -v candf="$work/candidates" '
  BEGIN {
    while ((getline l < basef) > 0) inbase[l]
    while ((getline l < allf) > 0) inall[l]
    while ((getline l < ownf) > 0) { split(l, a, "\t"); owner[a[1]] = a[2] }
    while ((getline l < candf) > 0) { split(l, a, "\t"); if (!(a[1] in pick) && (a[2] in owner)) pick[a[1]] = owner[a[2]] }
    while ((getline l < usedf) > 0) {
      split(l, a, "\t"); cls = a[1]; f = a[2]; files++
      if (!(f in pick)) { unowned++; continue }
      n = split(pick[f], pk, ", "); ok = 0
      for (i = 1; i <= n; i++) { sub(/:.*/, "", pk[i]); if ((cls == "build" && pk[i] in inbase) || (cls == "program" && pk[i] in inall)) ok = 1 }
      if (ok) continue
      p = pk[1]
      if (!(p in need)) { need[p] = f; needcls[p] = cls; order[++k] = p }
    }
    printf "deps: %d system files used (%d not from any package), mapped to Debian packages\n", files, unowned
    for (i = 1; i <= k; i++) {
      p = order[i]
      printf "deps: MISSING %s: needed by %s, but scripts/deps.sh%s neither lists it nor installs it through a Depends\n", \
        p, need[p], (needcls[p] == "program" ? " --test" : "")
    }
    exit (k > 0)
  }'
echo "deps: every package the build used comes with scripts/deps.sh"
