#!/usr/bin/env bash
# The library as a consumer sees it: installs the Release build to a temporary prefix, builds
# examples/custom_policies against it with find_package(spotkick), runs its 20 episodes (its
# own kicker and keeper policies) with the assets of the install, and checks that every one
# ended with an outcome and that its batch wrote 20 lines.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
prefix=build/install-check/prefix
work=build/install-check
rm -rf "$work"
mkdir -p "$work"
cmake --install build/release --prefix "$prefix" >"$work/install.log"
cmake -S examples/custom_policies -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$PWD/$prefix" >"$work/configure.log"
cmake --build "$work/example" >"$work/build.log"
out=$(cd "$work" && SPOTKICK_ASSETS="$PWD/prefix/share/spotkick/assets" ./example/custom_policies 20)
echo "$out" | tail -1
n=$(grep -cE '^episode .*: (goal|save|miss|out|timeout) ' <<<"$out" || true)
[ "$n" = 20 ] || { echo "check_install: $n of 20 example episodes ended with an outcome" >&2; echo "$out" >&2; exit 1; }
# The batch run by the example's own runner: its lines name the example's keeper policy.
lines=$(wc -l <"$work/custom_policies_batch/episodes.jsonl")
[ "$lines" = 20 ] || { echo "check_install: the example's batch wrote $lines lines, not 20" >&2; exit 1; }
# The installed Python module, with the installed assets it finds by itself.
if [ -d "$prefix"/lib/python3*/dist-packages/spotkick ]; then
  site=$(echo "$prefix"/lib/python3*/dist-packages)
  outcome=$(cd "$work" && env -u SPOTKICK_ASSETS PYTHONPATH="$PWD/${site#"$work"/}" /usr/bin/python3 -c '
import spotkick
assert spotkick.asset_dir().endswith("prefix/share/spotkick/assets"), spotkick.asset_dir()
s = spotkick.load_scenario(spotkick.asset_dir() + "/scenarios/no_keeper.yaml", perception={"source": "oracle"})
print(spotkick.Episode(s, 3).run()["outcome"])')
  [ "$outcome" = goal ] || { echo "check_install: the installed Python module's episode: '$outcome'" >&2; exit 1; }
fi
echo "check_install: installed tree, find_package(spotkick), the example and the Python module work"
