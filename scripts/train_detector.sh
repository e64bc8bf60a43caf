#!/usr/bin/env bash
# Trains the FFD fruit detector from scratch on this machine's CPU and exports it for the C++ side:
#   1. records the simulator's labelled frames (2 worlds x 2 trajectories, seeds 101/102, which no
#      figure uses) into $DRONEBEE_FFD_WORK/sim, skipping recordings already there;
#   2. trains (training/ffd/train.py) into $DRONEBEE_FFD_WORK/run, going on from the last checkpoint
#      when started again (stop it any time: Ctrl-C loses at most 100 iterations);
#   3. exports the best validation checkpoint to perception/models/ffd_apple.pt (+ .json sidecar)
#      and the C++ test's fixture (tests/data/ffd/), checking the TorchScript round trip.
# Needs ../shared/data/applebbch81_dev (or DRONEBEE_APPLE_DATA). Extra arguments go to train.py
# (e.g. --iters, --max-minutes). The shipped run trained for 56 min on a shared 2-core VM (the
# recordings take a few minutes more); an idle machine has not been timed.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export PATH="/usr/bin:$PATH"
WORK="${DRONEBEE_FFD_WORK:-$ROOT/build/ffd}"
DATA="${DRONEBEE_APPLE_DATA:-$ROOT/../shared/data/applebbch81_dev}"
if [ ! -f "$DATA/instances.json" ]; then
  echo "train_detector: no orchard photos at $DATA (set DRONEBEE_APPLE_DATA)" >&2
  exit 2
fi
"$ROOT/scripts/build.sh" dronebee
mkdir -p "$WORK/sim"
for spec in nominal_survey_101 nominal_survey_102 nominal_approach_101 nominal_approach_102 \
            crowded_survey_101 crowded_survey_102; do
  IFS=_ read -r world trajectory seed <<< "$spec"
  dir="$WORK/sim/$spec"
  [ -f "$dir/done" ] && continue
  rm -rf "$dir"
  echo "train_detector: recording $spec"
  "$ROOT/build/dronebee" sim record --world "$world" --trajectory "$trajectory" --seed "$seed" \
    --out "$dir" --duration 40 --quiet
  rm -rf "$dir/mav0/cam0" "$dir/mav0/cam1" "$dir/mav0/rgbd0/depth"  # training reads colour + labels
  touch "$dir/done"
done
/usr/bin/python3 "$ROOT/training/ffd/train.py" --out "$WORK/run" --real "$DATA" --sim "$WORK/sim/*" "$@"
frame=$(ls "$WORK/sim/nominal_survey_101/mav0/rgbd0/color/"*.png | sed -n 600p)
/usr/bin/python3 "$ROOT/training/ffd/export.py" --weights "$WORK/run/best.pt" --frame "$frame"
