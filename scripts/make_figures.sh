#!/usr/bin/env bash
# Regenerate the figures shown in the README (docs/images/*.svg) with the
# command-line tool's --svg output: no Python needed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build
pt=./build/examples/powertrain
mkdir -p docs/images
$pt perf paper000_hev --svg docs/images/traction_paper000_hev.svg >/dev/null
$pt cycle paper001_tmed_phev --cycle WLTC_3b --soc0 0.4 --svg docs/images/wltc_phev_rules.svg >/dev/null
$pt dp paper001_tmed_phev --cycle WLTC_3b --soc0 0.5 --svg docs/images/wltc_phev_dp.svg \
  --svg-engine docs/images/wltc_phev_dp_engine.svg >/dev/null
$pt sweep examples/studies/paper002_hf.json --svg-hf docs/images/paper002_hf.svg \
  --svg-sensitivity docs/images/paper002_sensitivity.svg >/dev/null
echo "figures: $(ls docs/images/*.svg | wc -l) SVG files in docs/images"
# rendered to PNG to look at (Debian's librsvg2-bin), beside the build
if command -v rsvg-convert >/dev/null; then
  mkdir -p build/figures
  for f in docs/images/*.svg; do rsvg-convert -w 800 "$f" -o "build/figures/$(basename "${f%.svg}").png"; done
  echo "rendered: build/figures/*.png"
fi
