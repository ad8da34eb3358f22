#!/usr/bin/env bash
# Reproduces Scorpion's own detector (data/models/scorpion-objects.onnx): renders a training set
# with `scorpion synth`, trains the network with Debian's python3-torch (tools/train_detector),
# exports it to ONNX and evaluates it with `scorpion eval` on a held-out set (other seed, seabed
# area, turbidity and light ranges). A benchmark-sized job of about an hour on 2 cores with the
# defaults (docs/benchmarks.md, "Scorpion's own detector"); never part of CI.
#   package-scripts/train-detector.sh [--out DIR] [--sets N] [--steps K | --minutes M]
#                                     [--seed S] [--install]
#   --sets N     training sets of 2000 images each (seeds 1000 .. 1000+N-1; default 2)
#   --steps K    batches of 16 (default 835, what the shipped model made); --minutes M
#                trains for a wall-clock budget instead (the schedule follows the time spent)
#   --install    copies the model and its class file into data/models
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out=build/detector sets=2 steps=835 minutes="" seed=1 install=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --sets) sets=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --minutes) minutes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --install) install=1; shift ;;
    *) echo "train-detector: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done

py=/usr/bin/python3
if ! "$py" -c "import torch" 2>/dev/null; then
  echo "train-detector: PyTorch is missing: apt-get install python3-torch (Debian 12)" >&2
  exit 1
fi
if ! "$py" -c "import PIL" 2>/dev/null; then
  echo "train-detector: PIL is missing: apt-get install python3-pil" >&2
  exit 1
fi
scorpion=build/release/server/scorpion
if [ ! -x "$scorpion" ]; then
  [ -f build/release/build.ninja ] || cmake --preset release
  cmake --build --preset release --target scorpion
fi

# The training sets and the held-out one never share a seed, a seabed area (north 0-30 m
# against 30-41 m), or the extremes of turbidity (training up to 5, held-out up to 6) and light.
mkdir -p "$out"
train_args=()
for ((k = 0; k < sets; k++)); do
  dir="$out/train_$((1000 + k))"
  if [ ! -f "$dir/dataset.json" ]; then
    "$scorpion" synth --kind objects --count 2000 --seed $((1000 + k)) --turbidity 0.2,5.0 \
      --light 0.6,1.4 --north 0,30 --out "$dir" &
  fi
  train_args+=(--data "$dir")
  # Two renders at a time: the machine has two cores.
  [ $((k % 2)) = 1 ] && wait
done
heldout="$out/heldout_9000"
if [ ! -f "$heldout/dataset.json" ]; then
  "$scorpion" synth --kind objects --count 600 --seed 9000 --turbidity 0.2,6.0 --light 0.45,1.6 \
    --north 30,40.96 --out "$heldout" &
fi
wait

budget=(--iterations "$steps")
[ -n "$minutes" ] && budget=(--minutes "$minutes")
(cd tools && nice "$py" -m train_detector "${train_args[@]}" --out "$root/$out/model" \
  --input 416x256 --channels 32 --warmup 50 --checkpoint-every 100 --seed "$seed" "${budget[@]}")

model="$out/model/scorpion-objects.onnx" names="$out/model/scorpion-objects.names"
"$scorpion" eval --dataset "$heldout" --detector yolo --option model="$model" \
  --option classes="$names" --option input=416x256 --option score=0.01 | tee "$out/eval.txt"
if [ "$install" = 1 ]; then
  mkdir -p data/models
  cp "$model" "$names" data/models/
  echo "train-detector: installed into data/models"
fi
