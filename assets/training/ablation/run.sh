#!/bin/bash
# Joint vs stereo-only ablation (issue 13, item 8): trains each arm and seed into runs/ablation/<arm>-s<seed>
# (resuming from a checkpoint there), then evaluates each model folder with geostereo eval --json on
# synthetic:16, :floor, :hard and Motorcycle (reported only). summarize.py makes the table.
cd "$(dirname "$0")/../../.."
export GEOSTEREO_PROGRESS=off NODEVICE_SELECT=1
B=${GEOSTEREO:-target/release/geostereo}
# Both arms start from the v3 bundle (the configs' init), which commit b0d8f5d holds.
if [ ! -d runs/ablation/base ]; then
  t=$(mktemp -d) && git archive b0d8f5d assets/model | tar -x -C "$t" && mkdir -p runs/ablation && mv "$t/assets/model" runs/ablation/base
fi
for s in 1 2 3; do for arm in joint stereo; do
  d=runs/ablation/$arm-s$s
  mkdir -p $d
  if [ ! -f $d/done ]; then
    if [ -f $d/checkpoint.safetensors ]; then r=--resume; else r=; fi
    $B train --config assets/training/ablation/$arm-s$s.json --out $d $r >> $d/stdout.log 2>&1 && touch $d/done || { echo "train $d failed"; continue; }
  fi
  for data in synthetic:16 synthetic:16:floor synthetic:16:hard assets/example/motorcycle; do
    n=$(echo $data | sed 's#assets/example/##; s#:#_#g')
    [ -s $d/eval-$n.json ] || $B eval --data $data --weights $d --json > $d/eval-$n.json.tmp 2>>$d/stdout.log && mv $d/eval-$n.json.tmp $d/eval-$n.json
  done
done; done
touch runs/ablation/finished
