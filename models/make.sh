#!/usr/bin/env bash
# Trains and assembles the pretrained models of one category into models/<category>/, exactly
# as the committed ones were made (configs/cpu.toml; about an hour on a 2-core machine for a
# two-part category). Usage: models/make.sh laptop [RUNS_DIR]
# Datasets: the KA-VAE and the latent model share one dataset (seed 2: 20 instances, 16 train /
# 4 test); the pose model has its own (seed 4: 40 instances, 32 / 8). The demo's object
# (procedural seed 1007) is in neither.
set -euo pipefail
cd "$(dirname "$0")/.."
CAT=${1:?usage: models/make.sh CATEGORY [RUNS_DIR]}
RUNS=${2:-runs/models-$CAT}
K=${KINEDIFF:-target/release/kinediff}
[ -x "$K" ] || cargo build --release
mkdir -p "$RUNS"
[ -f "$RUNS/data/manifest.json" ] || $K data generate --category "$CAT" --instances 20 --states 6 --views 8 --sdf-samples 50000 --seed 2 --out "$RUNS/data"
[ -f "$RUNS/pose-data/manifest.json" ] || $K data generate --category "$CAT" --instances 40 --states 8 --views 6 --sdf-samples 1000 --surface-samples 2000 --seed 4 --out "$RUNS/pose-data"
$K train vae --data "$RUNS/data" --config configs/cpu.toml --out "$RUNS/vae" --resume
$K train pose --data "$RUNS/pose-data" --config configs/cpu.toml --out "$RUNS/pose" --resume
$K train latent --vae "$RUNS/vae" --data "$RUNS/data" --config configs/cpu.toml --out "$RUNS/latent" --resume

OUT=models/$CAT
rm -rf "$OUT.partial" && mkdir -p "$OUT.partial/logs" "$OUT.partial/eval"
for m in vae pose latent; do
  last=$(ls -d "$RUNS/$m"/checkpoints/step_* | sort | tail -1)
  mkdir -p "$OUT.partial/$m"
  # Weights, header and config only: the optimiser state (optim.bpk) is for resuming.
  find "$last" -maxdepth 1 -type f ! -name optim.bpk -exec cp {} "$OUT.partial/$m/" \;
  cp "$RUNS/$m/loss.jsonl" "$OUT.partial/logs/$m-loss.jsonl"
  cp "$RUNS/$m/loss.png" "$OUT.partial/logs/$m-loss.png"
done
# The set's inference settings (inference.toml) were measured on the models they sit beside:
# kept, to be measured again on the new ones.
if [ -f "$OUT/inference.toml" ]; then cp "$OUT/inference.toml" "$OUT.partial/"; fi
rm -rf "$OUT" && mv "$OUT.partial" "$OUT"
$K eval vae --model "$OUT/vae" --data "$RUNS/data" --report "$OUT/eval/vae.json" | tee "$OUT/eval/vae.txt"
$K eval pose --model "$OUT/pose" --data "$RUNS/pose-data" --report "$OUT/eval/pose.json" | tee "$OUT/eval/pose.txt"
$K eval latent --vae "$OUT/vae" --latent "$OUT/latent" --data "$RUNS/data" --views 48 --report "$OUT/eval/latent.json" | tee "$OUT/eval/latent.txt"
$K eval recon --models "$OUT" --data "$RUNS/data" --views 48 --report "$OUT/eval/recon.json" | tee "$OUT/eval/recon.txt"
du -sh "$OUT"
