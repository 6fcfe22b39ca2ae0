#!/bin/bash
# tests/paraview/pvViews.sh: every tutorial's pvView.py, run with etc/paraview/pvbatch on the
# tutorial's start state (blockParticles only), must write its image, and the image must show
# the particles (tests/paraview/imageCoverage.py). Exit 77 (ctest: skipped) when no ParaView
# is found (etc/paraview/installParaView installs one).
set -u
project=$(cd "$(dirname "$(readlink -f "$0")")/../.." && pwd)
(. "$project/etc/paraview/paraviewEnvironment") 2> /dev/null || {
    echo "no ParaView (etc/paraview/installParaView): skipped"
    exit 77
}
. "$project/etc/bashrc"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
images=()
for script in "$project"/tutorials/*/*/pvView.py; do
    tutorial=$(dirname "$script")
    name=$(basename "$tutorial")
    cp -r "$tutorial" "$work/$name"
    (cd "$work/$name" && blockParticles > log.blockParticles 2>&1) || {
        echo "$name: blockParticles failed"
        status=1
        continue
    }
    output=$(cd "$work/$name" && "$project/etc/paraview/pvbatch" pvView.py 2>&1)
    image=$(sed -n 's/^wrote \(.*\.png\) .*/\1/p' <<< "$output")
    if [ -z "$image" ] || [ ! -s "$image" ]; then
        echo "$name: pvView.py wrote no image:"
        tail -n 5 <<< "$output"
        status=1
        continue
    fi
    images+=("$image")
done
[ ${#images[@]} -gt 0 ] && { "$project/etc/paraview/pvbatch" "$project/tests/paraview/imageCoverage.py" "${images[@]}" || status=1; }
echo "${#images[@]} tutorial views written"
exit $status
