# tools/rl-slurm, the Slurm job-array script of docs/output.md: it parses
# (bash -n and sh -n), refuses flags it cannot cut into strips, and its dry
# run prints the array and join it would submit and each task's command;
# run here one after the other, those commands make the picture a single
# render makes. A task renders its own strip from SLURM_ARRAY_TASK_ID.
. "$(dirname "$0")/lib.sh"
script="$RAYLAB_SOURCE_DIR/tools/rl-slurm"
cd "$work"
if command -v bash >/dev/null 2>&1; then
  bash -n "$script" || fail "bash -n: tools/rl-slurm does not parse"
fi
sh -n "$script" || fail "sh -n: tools/rl-slurm does not parse"
cp "$scenes/doc/4.10-lights.rl" scene.rl
flags="-w48 -h30 -ar2 --quiet"

# shellcheck disable=SC2086
expect_status 0 sh "$script" --dry-run --strips=4 --raylab="$RAYLAB" --join="$RAYLAB_TOOLS_DIR/rl-join" -iscene.rl -opicture.tga $flags
cp "$work/out" dry.txt
expect_stdout "# rl-slurm: picture.tga in 4 strips of 8 rows, one a Slurm array task; would submit:"
expect_stdout "#   sbatch --parsable --array=0-3 --cpus-per-task=1 --job-name=raylab-strips "
expect_stdout "#   sbatch --dependency=afterok:JOBID --job-name=raylab-join --wrap "
expect_stdout "$RAYLAB -iscene.rl -w48 -h30 -ar2 --quiet -opicture.strip0.tga --rows=0:8 -j1"
expect_stdout "$RAYLAB -iscene.rl -w48 -h30 -ar2 --quiet -opicture.strip3.tga --rows=24:30 -j1"
[ "$(grep -vc '^#' dry.txt)" = 5 ] || fail "expected 4 task commands and a join, have: $(grep -v '^#' dry.txt)"
grep -v '^#' dry.txt >run.sh
expect_status 0 sh run.sh
[ "$(ls picture.strip*.tga | wc -l)" = 4 ] || fail "expected 4 strips, have: $(ls picture.strip*)"
# shellcheck disable=SC2086
expect_status 0 "$RAYLAB" -iscene.rl -owhole.tga $flags
cmp -s picture.tga whole.tga || fail "the joined strips of the dry run's commands differ from a single render"

# As Slurm runs it: one task, one strip.
mv picture.strip2.tga dry-strip2.tga
# shellcheck disable=SC2086
expect_status 0 env SLURM_ARRAY_TASK_ID=2 sh "$script" --task --strips=4 --raylab="$RAYLAB" -opicture.tga -iscene.rl $flags
cmp -s picture.strip2.tga dry-strip2.tga || fail "task 2 did not render the strip the dry run's third command did"
# shellcheck disable=SC2086
expect_status 2 env SLURM_ARRAY_TASK_ID=4 sh "$script" --task --strips=4 --raylab="$RAYLAB" -opicture.tga -iscene.rl $flags
expect_stderr "task 4, but there are 4 strips"

# What it refuses, before submitting anything.
expect_status 2 sh "$script" --dry-run -iscene.rl -opicture.tga -w48
expect_stderr "the raylab flags must give the picture's height: -h<height>"
expect_status 2 sh "$script" --dry-run -iscene.rl -h30
expect_stderr "the raylab flags must name the output: -o<picture>"
expect_status 2 sh "$script" --dry-run -iscene.rl -opicture.tga -h30 --rows=0:4
expect_stderr "--rows is this script's to give"
expect_status 2 sh "$script" --dry-run -iscene.rl -opicture.tga -h30 -j4
expect_stderr "give --cpus=C, not -j4"
expect_status 2 sh "$script" --dry-run --strips=31 -iscene.rl -opicture.tga -h30
expect_stderr "31 strips of a picture 30 rows high"
expect_status 2 sh "$script" --dry-run --strips=0 -iscene.rl -opicture.tga -h30
expect_stderr "--strips takes a whole number of strips from 1, not '0'"
if ! command -v sbatch >/dev/null 2>&1; then
  expect_status 2 sh "$script" -iscene.rl -opicture.tga -h30
  expect_stderr "sbatch not found"
fi
finish
