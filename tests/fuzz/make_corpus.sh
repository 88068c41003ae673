#!/usr/bin/env bash
# Regenerates the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) and dictionaries
# (tests/fuzz/dict/<target>.dict) from the built CLI's own output: simulated scans cut down to a
# few dozen points and re-encoded (PCD ascii/binary/binary_compressed, KITTI .bin, Velodyne
# packets in pcaps, ROS 1 messages and bags), sample files and models from a small pipeline
# (tests/fuzz/corpus_pipeline.yaml), and copies of the shipped pipelines, scenarios and sweeps.
#
#   tests/fuzz/make_corpus.sh [BUILD_DIR] [--no-check]
#
# BUILD_DIR defaults to build/ at the repository root; it must hold bin/pnlidar. Everything is
# deterministic (fixed seeds and stamps): running it twice gives the same bytes. At the end every
# seed the CLI can read is read back (pnlidar convert / validate / sweep --dry-run / simulate /
# a classifier run for the models); --no-check skips that.
# Needs: python3 (byte fiddling, PyYAML not needed) and a python with the ROS 1 `rosbag`
# module for the bags ($ROS_PYTHON, default /usr/bin/python3).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build="$root/build"
check=1
for a in "$@"; do
  case "$a" in
    --no-check) check=0 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) build="$a" ;;
  esac
done
build=$(cd "$build" && pwd)
cli="$build/bin/pnlidar"
[[ -x "$cli" ]] || { echo "make_corpus: no $cli (give the build folder)" >&2; exit 2; }
PY=${PYTHON:-python3}
ROSPY=${ROS_PYTHON:-/usr/bin/python3}
"$ROSPY" -c 'import rosbag, genpy' 2>/dev/null || { echo "make_corpus: $ROSPY has no rosbag module (set ROS_PYTHON)" >&2; exit 2; }

corpus="$here/corpus"
dict="$here/dict"
work=$(mktemp -d "${TMPDIR:-/tmp}/pnlidar-corpus.XXXXXX")
trap 'rm -rf "$work"' EXIT
export PNLIDAR_CORPUS="$corpus" PNLIDAR_WORK="$work" PNLIDAR_ROOT="$root"

targets=(pcd kitti_velodyne kitti_label kitti_calib pcap velodyne_packets ros_messages rosbag
         pipeline_yaml scenario_yaml model_json samples samples_sidecar sweep)
for t in "${targets[@]}"; do rm -rf "${corpus:?}/$t"; mkdir -p "$corpus/$t"; done
mkdir -p "$dict"

say() { echo "make_corpus: $*"; }

# ---------------------------------------------------------------------------------------------
# 1. Our own scans: three frames of the tiny scenario (VLP-16, PCD + L-CAS labels), one frame
#    with the HDL-64E, and a two-frame bag (PointCloud2 + /tf), all with a fixed noise seed.
say "simulating"
"$cli" simulate tiny -n 3 --seed 1 -q -o "$work/sim"
"$cli" simulate tiny -n 1 --seed 1 --sensor hdl64e -q -o "$work/sim64"
"$cli" simulate tiny -n 2 --seed 1 -q -o "$work/sim.bag"

# ---------------------------------------------------------------------------------------------
# 2. PCD, KITTI, pcap and raw packet seeds (python3, no ROS).
say "pcd, kitti, pcap, packets"
"$PY" "$here/seeds/gen_main.py"

# Our own writer's bag: three 60-point frames with their labels (PointCloud2 + /tf).
"$cli" convert "$work/small" -o "$work/cli_small.bag" -q

# ---------------------------------------------------------------------------------------------
# 3. ROS 1 messages and bags (the rosbag python module).
say "ros messages, bags"
"$ROSPY" "$here/seeds/gen_ros.py" 2> >(grep -v "md5sum of loaded type" >&2)

# ---------------------------------------------------------------------------------------------
# 4. Sample files, their sidecars and origins, and models: tests/fuzz/corpus_pipeline.yaml on the
#    tiny scenario (20 positives, 20 negatives) with three feature sets, then `pnlidar train`.
say "samples and models"
run_samples() {  # name, feature set
  "$cli" run "$here/corpus_pipeline.yaml" -q -o "$work/samples_$1" --set "features.set=$2"
}
run_samples f1-f4 "[f1, f2, f3, f4]"
run_samples f2_f5 "[f2, f5]"
run_samples paper "[f1, f2, f3, f4, f8, f9, f10]"
train() {  # samples run, classifier, name, extra --set...
  local run=$1 classifier=$2 name=$3
  shift 3
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$cli" train "$work/samples_$run/samples.libsvm" -q -o "$work/train_$name" --classifier "$classifier" "${sets[@]}"
  cp "$work/train_$name/models/classify/latest.json" "$corpus/model_json/$name.json"
}
train f1-f4 svm svm_f1-f4
train f2_f5 svm svm_f2_f5 classify.C=2 classify.gamma=0.5
train paper svm svm_paper_71
train f1-f4 random_trees random_trees_f1-f4 classify.trees=3 classify.max_depth=4
train f2_f5 random_trees random_trees_f2_f5 classify.trees=2 classify.max_depth=3 classify.active_vars=2
train paper random_trees random_trees_paper_71 classify.trees=4 classify.max_depth=3

"$PY" "$here/seeds/gen_samples.py"

# ---------------------------------------------------------------------------------------------
# 5. Shipped pipelines, scenarios and sweeps.
say "pipelines, scenarios, sweeps"
for p in demo.yaml segmentation/four_clusterers.yaml segmentation/kitti.yaml classification/offline_svm.yaml \
         learning/online_stationary.yaml learning/online_moving.yaml learning/online_places.yaml \
         learning/online_moving_places.yaml tracking/people.yaml ros/live.yaml \
         ros/train_model.yaml bench/refine.yaml; do
  cp "$root/pipelines/$p" "$corpus/pipeline_yaml/$(echo "$p" | tr / _)"
done

"$PY" "$here/seeds/gen_yaml.py"

# ---------------------------------------------------------------------------------------------
# 6. Dictionaries.
say "dictionaries"
{
  echo "# PCD header keywords, data encodings, field names and types (tests/fuzz/make_corpus.sh)"
  for w in "# .PCD v0.7 - Point Cloud Data file format" VERSION FIELDS COLUMNS SIZE TYPE COUNT WIDTH HEIGHT \
           VIEWPOINT POINTS DATA ascii binary binary_compressed "VERSION 0.7" "VERSION .7" \
           "VIEWPOINT 0 0 0 1 0 0 0" "DATA ascii\x0a" "DATA binary\x0a" "DATA binary_compressed\x0a" \
           x y z intensity ring channel time t time_stamp timestamp instance label rgb normal_x _ \
           F I U "SIZE 4 4 4 4 2 4 4 1" "TYPE F F F F U F I U" "COUNT 1 1 1 1 1 1 1 1" \
           "FIELDS x y z intensity ring time instance label" nan inf -inf 1e38; do
    printf 'kw="%s"\n' "$w"
  done
  printf 'kw="%s"\n' '\x00\x00\x00\x00' '\xff\xff\xff\xff' '\x00\x00\xc0\x7f' '\x1f' '\xe0\x00' '\xff\x1f'
} > "$dict/pcd.dict"

{
  echo "# KITTI label_2 types and typical fields (tests/fuzz/make_corpus.sh)"
  for w in Car Van Truck Pedestrian Person_sitting Cyclist Tram Misc DontCare -1 -10 -1000 0.00 1.00 3 \
           "DontCare -1 -1 -10 " " -1 -1 -1 -1000 -1000 -1000 -10" 1.57 -1.57 3.14159 nan inf 1e39 ; do
    printf 'kw="%s"\n' "$w"
  done
} > "$dict/kitti_label.dict"

{
  echo "# KITTI calibration keys, object and tracking spellings (tests/fuzz/make_corpus.sh)"
  for w in "P0:" "P1:" "P2:" "P3:" "R0_rect:" "Tr_velo_to_cam:" "Tr_imu_to_velo:" R_rect Tr_velo_cam Tr_imu_velo \
           "Tr:" "R0_rect: 1 0 0 0 1 0 0 0 1" "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0" 0.000000e+00 \
           1.000000e+00 -7.533745e-03 nan inf 1e308 ; do
    printf 'kw="%s"\n' "$w"
  done
} > "$dict/kitti_calib.dict"

{
  echo "# Pipeline schema, keys, stage types and their parameter and port names from \`pnlidar plugins\`"
  echo "# and \`pnlidar describe\` (tests/fuzz/make_corpus.sh)"
  for w in "schema: pnlidar.pipeline/v1" pnlidar.pipeline/v1 schema name description extends set seed frames \
           execution plugin_paths inputs stages type outputs params resources deterministic workers on_error \
           fail skip_frame true false yes no on off null "~" '${PCD_DIR:-x}' '${X}' '${VAR:-../../sim}' '$$' \
           "- name: " "stages:\x0a  - name: a\x0a    type: " "inputs: {cloud: source.cloud}" "params: {" ".cloud" \
           ".clusters" ".features" ".detections" ".samples" ".tracks" ".truth" "[[0, 10, 1]]" "[0, -1]" \
           "set:\x0a  - a.inputs.in=b.out" ".inputs." "&a" "*a" "<<: *a" "!!str" "---" "..." "{}" "[]" '"' "'" ": " "- " "#"; do
    printf 'kw="%s"\n' "${w//\"/\\\"}"
  done
  "$cli" plugins | awk 'NR > 1 {print $1}' > "$work/types.txt"
  while read -r t; do printf 'type="%s"\n' "$t"; done < "$work/types.txt"
  while read -r t; do "$cli" describe "$t"; done < "$work/types.txt" |
    awk '/^(Inputs|Outputs|Parameters|Shared resources):/ {on = 1; next} /^[A-Za-z]/ {on = 0}
         on && /^  [a-z_][a-z_0-9]* / {print $1}' | sort -u | while read -r p; do printf 'key="%s"\n' "$p"; done
} > "$dict/pipeline_yaml.dict"

{
  echo "# Simulator scenario keys and names (libs/sim/src/scenario_*.cpp; tests/fuzz/make_corpus.sh)"
  for w in name description extends frames duration layout_seed idle_motion materials sensor robot room objects \
           people crowds model mount_height rate_hz columns min_range max_range range_noise_sigma dropout_prob \
           pose path speed start_offset repeat odometry_noise translation_per_m rotation_per_rad rotation_per_m \
           bounds wall_height ceiling_height top_reflectivity bottom_reflectivity type at from to radius size yaw \
           height base_z thickness material class reflectivity transmission grazing_dropout_deg kind heading \
           heights waypoints start_time end_time seat_height count area spacing mix floor_material \
           wall_material ceiling_material carpet clothing concrete fabric floor_tiles foliage hair metal painted \
           plastic shoes skin wire_mesh wood \
           box cylinder wall glass pillar table chair bench plant bin trolley background floor ceiling furniture \
           walker child standing sitting trolley_pusher group none loop pingpong restart sway fidget \
           vlp16 hdl32e hdl64e os1-64 os1-128 "[0, 0]" "[[0, 0], [1, 1]]" "{type: pillar, at: [1, 1], radius: 0.3}" \
           "{kind: walker, height: 1.8, speed: 1.2, path: [[5, -2], [5, 2]], repeat: pingpong}"; do
    printf 'kw="%s"\n' "$w"
  done
} > "$dict/scenario_yaml.dict"

{
  echo "# Model files (pnlidar.model/v1) of the svm and random_trees families (tests/fuzz/make_corpus.sh)"
  for w in format pnlidar.model/v1 family svm random_trees signature dimension round positives negatives \
           training scaling min max coefficients support_vectors gamma rho prob_a prob_b decision opencv_yaml \
           C grid_search balance subsample seed trees max_depth min_sample_count active_vars \
           pnlidar.features/1:f1,f2,f3,f4 "%YAML:1.0" opencv_ml_rtrees is_classifier var_all var_count \
           ord_var_count cat_var_count training_params var_idx var_type cat_ofs class_labels missing_subst \
           oob_error ntrees nodes depth value norm_class_idx splits var quality le "{ var:0, quality:1., le:0. }" \
           null true false 1e999 -0.0 NaN Infinity "[]" "{}" "[[" "]]" ; do
    printf 'kw="%s"\n' "$w"
  done
  printf 'kw="%s"\n' '\"format\":\"pnlidar.model/v1\"' '\"family\":\"svm\"' '\"family\":\"random_trees\"' '\\n'
} > "$dict/model_json.dict"

{
  echo "# Sweep files (tools/pnlidar/sweep/sweep_parse.cpp; tests/fuzz/make_corpus.sh)"
  for w in "schema: pnlidar.sweep/v1" pnlidar.sweep/v1 schema name description pipelines axes exclude include \
           metrics workers slurm path set env seed partition time cpus_per_task sbatch pipeline "__" \
           "/proc/self/exe" "{name: a, path: /proc/self/exe}" "source.frames=10" "stages.cluster.median_ms" \
           "seg_adaptive.precision" "[1, 2, 3]" "{a: [], b: [x.y=1]}" "~" "null"; do
    printf 'kw="%s"\n' "$w"
  done
} > "$dict/sweep.dict"

{
  echo "# Sample sidecars and origins files (plugins/learning/batch; tests/fuzz/make_corpus.sh)"
  for w in signature dimension "{\"dimension\": 14, \"signature\": \"pnlidar.features/1:f1,f2,f3,f4\"}" \
           pnlidar.features/1: frame,port,sequence,cluster,track,evidence,expert frame,port,sequence,cluster,track,expert \
           initial positive negative file truth p n random -1 4294967296 1e39 nan; do
    printf 'kw="%s"\n' "${w//\"/\\\"}"
  done
} > "$dict/samples_sidecar.dict"

{
  echo "# LIBSVM rows (the first byte of an input picks the dimension; tests/fuzz/make_corpus.sh)"
  for w in "+1 " "-1 " "1 " " 1:" " 2:" " 14:" " 24:" " 25:" " 0:" ":" "1e39" "nan" "inf" "-0" "\x0a" "\x0d\x0a"; do
    printf 'kw="%s"\n' "$w"
  done
} > "$dict/samples.dict"

ros_common() {
  for w in x y z intensity ring time t reflectivity ambient range rgb velodyne odom base_link map \
           sensor_msgs/PointCloud2 velodyne_msgs/VelodyneScan nav_msgs/Odometry tf2_msgs/TFMessage tf/tfMessage; do
    printf 'kw="%s"\n' "$w"
  done
  # A string's length (uint32 LE) with its bytes, field datatypes (1..8), counts.
  printf 'kw="%s"\n' '\x01\x00\x00\x00x' '\x01\x00\x00\x00y' '\x01\x00\x00\x00z' '\x09\x00\x00\x00intensity' \
    '\x04\x00\x00\x00ring' '\x04\x00\x00\x00time' '\x08\x00\x00\x00velodyne' '\x00\x00\x00\x00' '\x01\x00\x00\x00' \
    '\xff\xff\xff\xff' '\x00\x00\x00\x80' '\x07' '\x08' '\x04' '\x02' '\xb6\x04\x00\x00' '\xff\xee' '\x37\x22' '\x39\x28'
}
{
  echo "# ROS 1 message bodies: field names, frames, datatypes and serialized counts (tests/fuzz/make_corpus.sh)"
  ros_common
} > "$dict/ros_messages.dict"
{
  echo "# ROS 1 bags (format 2.0): record header fields, op codes, compressions, datatypes (tests/fuzz/make_corpus.sh)"
  ros_common
  printf 'kw="%s"\n' '#ROSBAG V2.0\x0a' 'op=\x01' 'op=\x02' 'op=\x03' 'op=\x04' 'op=\x05' 'op=\x06' 'op=\x07' \
    index_pos= conn_count= chunk_count= compression= compression=none compression=lz4 compression=bz2 size= conn= \
    time= topic= ver= count= chunk_pos= start_time= end_time= type= md5sum= message_definition= callerid= latching= \
    'ver=\x01\x00\x00\x00' '\x04\x22\x4d\x18' 'BZh91AY&SY' /velodyne_points /velodyne_packets /tf /odom \
    1158d486dd51d683ce2f1be655c3c181 50804fc9533a0e579e6322c04ae70566 cd5e73d190d741a2f92e81eda573aca7 \
    94810edda583a504dfda3829e70d7eec
} > "$dict/rosbag.dict"
{
  echo "# pcap headers, link layers, IPv4/UDP and Velodyne packet markers (tests/fuzz/make_corpus.sh)"
  printf 'kw="%s"\n' '\xd4\xc3\xb2\xa1' '\xa1\xb2\xc3\xd4' '\x4d\x3c\xb2\xa1' '\x02\x00\x04\x00' '\x01\x00\x00\x00' \
    '\x71\x00\x00\x00' '\x65\x00\x00\x00' '\x14\x01\x00\x00' '\xe4\x00\x00\x00' '\x0c\x00\x00\x00' '\xff\xff\x00\x00' \
    '\x08\x00' '\x81\x00' '\x88\xa8' '\x08\x06' '\x45\x00' '\x11' '\x09\x40' '\x20\x74' '\x04\xbe' \
    '\xff\xee' '\x37\x22' '\x38\x22' '\x39\x22' '\x37\x28' '\x39\x28' '\xa0\x8c' '\x40\x00' '\x20\x00'
} > "$dict/pcap.dict"
cp "$dict/pcap.dict" "$dict/velodyne_packets.dict"
sed -i '1s/.*/# Velodyne packets and the link-layer frames they arrive in (tests\/fuzz\/make_corpus.sh)/' "$dict/velodyne_packets.dict"

# ---------------------------------------------------------------------------------------------
# 7. Sizes, and every seed read back by the CLI where it reads that format.
du -sh "$corpus"
for t in "${targets[@]}"; do printf '  %-18s %3d files %6s\n' "$t" "$(ls "$corpus/$t" | wc -l)" "$(du -sh "$corpus/$t" | cut -f1)"; done
[[ $check == 1 ]] || exit 0

say "reading every seed back"
refused=0
refuse() { echo "REFUSED: $*" >&2; refused=$((refused + 1)); }
ok() { :; }
for f in "$corpus"/pcd/*.pcd; do
  out="$work/check/$(basename "$f")"
  if "$cli" convert "$f" -o "$out" -q > "$work/log" 2>&1; then ok; else refuse "pnlidar convert $f: $(tail -2 "$work/log")"; fi
done
for f in "$corpus"/pcap/*.pcap "$corpus"/rosbag/*.bag; do
  out="$work/check/$(basename "$f")"
  if "$cli" convert "$f" -o "$out" -q > "$work/log" 2>&1; then ok
  elif [[ $f == */header_only.pcap ]] && grep -q "no Velodyne data packets" "$work/log"; then
    echo "  note: $(basename "$f"): no packets, refused by sources.pcap as expected (the fuzz target reads it)"
  else refuse "pnlidar convert $f: $(tail -2 "$work/log")"; fi
  grep -iq "warning" "$work/log" && echo "  note: $(basename "$f"): $(grep -i warning "$work/log" | head -1)"
done
# KITTI: every scan, label and calibration file as frames of one KITTI folder.
k="$work/check/kitti"
mkdir -p "$k/velodyne" "$k/label_2" "$k/calib"
mapfile -t velos < <(ls "$corpus"/kitti_velodyne/*)
mapfile -t labels < <(ls "$corpus"/kitti_label/*)
mapfile -t calibs < <(ls "$corpus"/kitti_calib/*)
n=${#velos[@]}; (( ${#labels[@]} > n )) && n=${#labels[@]}; (( ${#calibs[@]} > n )) && n=${#calibs[@]}
for ((i = 0; i < n; i++)); do
  id=$(printf '%06d' "$i")
  cp "${velos[i % ${#velos[@]}]}" "$k/velodyne/$id.bin"
  cp "${labels[i % ${#labels[@]}]}" "$k/label_2/$id.txt"
  cp "${calibs[i % ${#calibs[@]}]}" "$k/calib/$id.txt"
done
if "$cli" convert "$k" -o "$work/check/kitti_out" -q > "$work/log" 2>&1; then ok; else refuse "pnlidar convert (KITTI folder of the kitti_* seeds): $(tail -3 "$work/log")"; fi
for f in "$corpus"/pipeline_yaml/*.yaml; do
  orig="$root/pipelines/$(basename "$f" | sed 's|_|/|')"
  [[ -f "$orig" ]] || orig="$here/corpus_pipeline.yaml"
  if "$cli" validate "$orig" > "$work/log" 2>&1; then ok; else refuse "pnlidar validate $orig: $(tail -2 "$work/log")"; fi
done
for f in "$corpus"/scenario_yaml/*.yaml; do
  if "$cli" simulate "$f" -n 1 -q -o "$work/check/scen_$(basename "$f" .yaml)" > "$work/log" 2>&1; then ok; else refuse "pnlidar simulate $f: $(tail -2 "$work/log")"; fi
done
for f in "$corpus"/sweep/*.yaml; do
  [[ $f == *_self_exe.yaml ]] && continue
  if "$cli" sweep "$root/pipelines/sweeps/$(basename "$f")" --dry-run -o "$work/check/sweep" -q > "$work/log" 2>&1; then ok
  else refuse "pnlidar sweep --dry-run $(basename "$f"): $(tail -2 "$work/log")"; fi
done
for f in "$corpus"/model_json/*.json; do
  family=$(grep -o '"family":"[a-z_]*"' "$f" | cut -d'"' -f4)
  run=f1-f4; [[ $f == *f2_f5* ]] && run=f2_f5; [[ $f == *paper* ]] && run=paper
  feat=$(grep -o '"signature":"[^"]*"' "$f" | cut -d: -f3 | tr -d '"' | sed 's/,/, /g')
  cat > "$work/score.yaml" <<EOF
schema: pnlidar.pipeline/v1
name: score-seed-model
seed: 1
stages:
  - {name: source, type: sources.simulator, params: {scenario: "$root/pipelines/scenarios/tiny.yaml", frames: 3}}
  - {name: ground, type: filters.ground_z, inputs: {cloud: source.cloud}, params: {z_min: -0.7}}
  - {name: cluster, type: clustering.adaptive, inputs: {cloud: ground.cloud}}
  - {name: candidates, type: filters.human_size, inputs: {clusters: cluster.clusters}}
  - {name: features, type: features.cluster, inputs: {clusters: candidates.clusters}, params: {set: [$feat]}}
  - {name: classify, type: classifiers.$family, inputs: {features: features.features}, params: {model: "$f"}}
EOF
  if "$cli" run "$work/score.yaml" -q -o "$work/check/score" > "$work/log" 2>&1; then ok; else refuse "model $f: $(tail -2 "$work/log")"; fi
done
for f in "$corpus"/samples/*; do
  d=$(( $(od -An -tu1 -N1 "$f" | tr -d ' ') % 24 + 1 ))
  s="$work/check/$(basename "$f").libsvm"
  tail -c +2 "$f" > "$s"
  printf '{"dimension": %d, "signature": "fuzz-signature"}\n' "$d" > "$s.json"
  [[ -s $s ]] || continue
  if "$cli" train "$s" -q -o "$work/check/train" > "$work/log" 2>&1; then ok
  else echo "  note: pnlidar train $(basename "$f") (dimension $d): $(tail -1 "$work/log")"; fi
done
if (( refused > 0 )); then echo "make_corpus: $refused seeds refused" >&2; exit 1; fi
say "every seed read back"
