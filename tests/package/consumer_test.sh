#!/usr/bin/env bash
# A user's view of the installed library (issue 11): install into a temporary
# prefix, build examples/safest_object.cpp out of tree with find_package(unpile)
# and again with pkg-config, run both on a bundled pile, and check that they
# answer as the in-tree build of the same program does. Then the README's C++
# and Python snippets, pasted as they are, against the same prefix: both must
# print the safest objects that the installed CLI finds.
#   consumer_test.sh BUILD_DIR SOURCE_DIR IN_TREE_SAFEST_OBJECT
set -euo pipefail
build=$1 source=$2 in_tree=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
scene=$source/examples/boxes20_detected.json

cmake --install "$build" --prefix "$prefix" > /dev/null
test -x "$prefix/bin/unpile" || { echo "the CLI is not installed"; exit 1; }
"$prefix/bin/unpile" --version

# CMake: find_package(unpile CONFIG REQUIRED) and unpile::unpile.
cmake -S "$source/examples" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/cmake-build" > /dev/null
# pkg-config: static archives need their private dependencies (--static).
export PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name unpile.pc)")
# shellcheck disable=SC2046
# (The rpath matters only for a shared build in a prefix the loader does not search.)
g++ -std=c++20 -O1 "$source/examples/safest_object.cpp" -o "$work/pkgconfig-safest" \
    $(pkg-config --cflags unpile) $(pkg-config --static --libs unpile) -Wl,-rpath,"$(pkg-config --variable=libdir unpile)"

expected=$("$in_tree" "$scene")
grep -q '^take first: ' <<< "$expected" || { echo "in-tree program gave no answer: $expected"; exit 1; }
for program in "$work/cmake-build/safest_object" "$work/pkgconfig-safest"; do
  answer=$("$program" "$scene")
  if [ "$answer" != "$expected" ]; then
    echo "$program answered differently from the in-tree build:"; diff <(echo "$expected") <(echo "$answer"); exit 1
  fi
done
# The README's snippets (its first cmake, cpp and python blocks), run from the
# repository as the README says.
block() { awk -v lang="$1" '$0 == "```" lang {on = 1; next} on && $0 == "```" {exit} on' "$source/README.md"; }
mkdir "$work/readme-cpp"
block cpp > "$work/readme-cpp/main.cpp"
{ echo 'cmake_minimum_required(VERSION 3.22)'; echo 'project(app LANGUAGES CXX)'; echo 'set(CMAKE_CXX_STANDARD 20)'
  echo 'add_executable(app main.cpp)'; block cmake; } > "$work/readme-cpp/CMakeLists.txt"
cmake -S "$work/readme-cpp" -B "$work/readme-cpp/build" -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$work/readme-cpp/build" > /dev/null
cd "$source"
cli_safest=$("$prefix/bin/unpile" refine "$scene" | "$prefix/bin/unpile" analyze - |
             /usr/bin/python3 -c 'import json, sys; print(" ".join(json.load(sys.stdin)["safest"]))')
cpp_safest=$("$work/readme-cpp/build/app" | tr '\n' ' ' | sed 's/ $//')
[ "$cpp_safest" = "$cli_safest" ] || { echo "README C++: '$cpp_safest', CLI: '$cli_safest'"; exit 1; }
python_dir=$(dirname "$(dirname "$(find "$prefix" -path '*/unpile/__init__.py')")")
python_output=$(block python | PYTHONPATH=$python_dir /usr/bin/python3 -)
python_safest=$(head -1 <<< "$python_output" |
                /usr/bin/python3 -c 'import ast, sys; print(" ".join(ast.literal_eval(sys.stdin.read())))')
[ "$python_safest" = "$cli_safest" ] || { echo "README Python: '$python_safest', CLI: '$cli_safest'"; exit 1; }
echo "README snippets (C++ and Python, installed): safest $cli_safest, as the CLI says"

echo "installed package: find_package and pkg-config consumers agree with the in-tree build ($(tail -1 <<< "$expected"))"
