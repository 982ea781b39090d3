#!/usr/bin/env bash
# Runs every shell example of README.md and docs/*.md that is marked runnable (a fence
# opened as ```sh runnable), so that the docs cannot rot. Each block runs with bash -e in a
# temporary folder of its own, where plans/ and examples/ are the source's and build/cdpr the build's, so that
# its outputs (out/...) land there. Exits non-zero naming the file and line of every block
# that fails.
#   run_doc_examples.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$(cd "$1" && pwd) source=$(cd "$2" && pwd)
status=0 count=0
for doc in "$source/README.md" "$source"/docs/*.md; do
  line=0 block="" start=0 inside=0
  while IFS= read -r text || [ -n "$text" ]; do
    line=$((line + 1))
    if [ $inside -eq 0 ] && [ "$text" = '```sh runnable' ]; then
      inside=1 start=$line block=""
    elif [ $inside -eq 1 ] && [ "$text" = '```' ]; then
      inside=0 count=$((count + 1))
      work=$(mktemp -d "${TMPDIR:-/tmp}/cdpr-doc.XXXXXX")
      ln -s "$source/plans" "$work/plans" && ln -s "$source/examples" "$work/examples" && mkdir "$work/build" && ln -s "$build/cdpr" "$work/build/cdpr"
      if ! (cd "$work" && bash -e -c "$block") >"$work/log" 2>&1; then
        echo "${doc#$source/}:$start: the example fails:"; sed 's/^/  /' "$work/log" | tail -20
        status=1
      fi
      rm -rf "$work"
    elif [ $inside -eq 1 ]; then
      block+="$text"$'\n'
    fi
  done <"$doc"
done
[ $count -gt 0 ] || { echo "no runnable example found"; exit 1; }
[ $status -eq 0 ] && echo "docs: $count runnable examples run"
exit $status
