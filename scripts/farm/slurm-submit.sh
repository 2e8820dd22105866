#!/bin/sh
# SPDX-License-Identifier: MIT
# Submits a Lucerna render to Slurm as a job array (docs/farm.md).
#
#   slurm-submit.sh [OPTIONS] --frames A-B[:STEP] SCENE OUT            one task per frame (or chunk)
#   slurm-submit.sh [OPTIONS] --tiles N [--frame F] SCENE OUT          one task per tile, then a
#                                                                      merge job (afterok)
# OUT is lucerna's -o: a frame pattern (render/frame-####.png) for frames, the merged image for
# tiles (the tiles go to OUT.tiles/). Every task runs
#   lucerna render SCENE --frame F --no-overwrite --threads $SLURM_CPUS_PER_TASK ...
# so a resubmission renders only what is missing.
#
# Options (each passed to sbatch as written here):
#   --partition P       -p P
#   --throttle N        at most N tasks at once (--array=...%N)
#   --cpus N            --cpus-per-task=N (lucerna --threads N), default 1
#   --mem M             --mem=M per task (e.g. 2G)
#   --time T            --time=T per task (e.g. 00:30:00)
#   --chunk K           frames per task (default 1)
#   --logs DIR          per-task logs DIR/%x-%A_%a.log (default OUT's folder /logs)
#   --lucerna PATH      the lucerna binary the nodes run (default: `command -v lucerna`)
#   --name NAME         the job name (default lucerna)
#   --sbatch-arg ARG    any further sbatch argument (repeatable)
#   --dry-run           print the sbatch commands instead of running them
#   -- ARGS...          further lucerna render arguments (--set KEY=VALUE ...)
# Prints the job id of the array (and of the merge job) on standard output.
set -eu

die() { echo "slurm-submit: error: $*" >&2; exit 2; }
quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"; }

partition= throttle= cpus=1 mem= time= chunk=1 logs= lucerna= name=lucerna frames= tiles= frame= dry=0
extra_sbatch= scene= out= extra=
while [ $# -gt 0 ]; do
    case $1 in
    --partition) partition=$2; shift 2 ;;
    --throttle) throttle=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --mem) mem=$2; shift 2 ;;
    --time) time=$2; shift 2 ;;
    --chunk) chunk=$2; shift 2 ;;
    --logs) logs=$2; shift 2 ;;
    --lucerna) lucerna=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --frame) frame=$2; shift 2 ;;
    --tiles) tiles=$2; shift 2 ;;
    --sbatch-arg) extra_sbatch="$extra_sbatch $(quote "$2")"; shift 2 ;;
    --dry-run) dry=1; shift ;;
    --) shift; for a in "$@"; do extra="$extra $(quote "$a")"; done; break ;;
    -*) die "unknown option $1" ;;
    *) if [ -z "$scene" ]; then scene=$1; elif [ -z "$out" ]; then out=$1; else die "unexpected argument $1"; fi; shift ;;
    esac
done
[ -n "$scene" ] && [ -n "$out" ] || die "usage: slurm-submit.sh [OPTIONS] (--frames A-B[:STEP] | --tiles N [--frame F]) SCENE OUT"
[ -n "$frames" ] || [ -n "$tiles" ] || die "give --frames A-B[:STEP] or --tiles N"
[ -z "$frames" ] || [ -z "$tiles" ] || die "--frames and --tiles do not mix"
[ -n "$lucerna" ] || lucerna=$(command -v lucerna || true)
[ -n "$lucerna" ] || die "no lucerna on PATH: give --lucerna PATH (a path the nodes can run)"
case $lucerna in /*) ;; *) lucerna=$(cd "$(dirname "$lucerna")" && pwd)/$(basename "$lucerna") ;; esac
case $scene in /*) ;; *) scene=$(pwd)/$scene ;; esac
case $out in /*) ;; *) out=$(pwd)/$out ;; esac
[ -n "$logs" ] || logs=$(dirname "$out")/logs
mkdir -p "$logs" "$(dirname "$out")"

common="--job-name=$(quote "$name") --cpus-per-task=$cpus --parsable"
[ -z "$partition" ] || common="$common --partition=$(quote "$partition")"
[ -z "$mem" ] || common="$common --mem=$(quote "$mem")"
[ -z "$time" ] || common="$common --time=$(quote "$time")"
common="$common$extra_sbatch"
submit() { # submit SBATCH-ARGS...: runs (or prints) sbatch, prints the job id
    if [ $dry = 1 ]; then echo "sbatch $*" >&2; echo 0; else eval "sbatch $*"; fi
}
L=$(quote "$lucerna") S=$(quote "$scene")

if [ -n "$frames" ]; then
    first=${frames%%-*} rest=${frames#*-}
    last=${rest%%:*} step=1
    case $rest in *:*) step=${rest#*:} ;; esac
    for v in "$first" "$last" "$step" "$chunk"; do
        case $v in '' | *[!0-9]*) die "--frames A-B[:STEP] and --chunk K take whole numbers" ;; esac
    done
    [ "$last" -ge "$first" ] && [ "$step" -ge 1 ] && [ "$chunk" -ge 1 ] || die "bad --frames or --chunk"
    count=$(( (last - first) / step + 1 ))
    tasks=$(( (count + chunk - 1) / chunk ))
    array="0-$((tasks - 1))"
    [ -z "$throttle" ] || array="$array%$throttle"
    # Task k renders frames first + k·chunk·step … (chunk frames, step apart, at most last).
    body="a=\$((${first} + SLURM_ARRAY_TASK_ID * ${chunk} * ${step})); b=\$((a + (${chunk} - 1) * ${step})); [ \$b -le ${last} ] || b=${last}; exec $L render $S --frames \$a-\$b:${step} --no-overwrite --threads \$SLURM_CPUS_PER_TASK --progress lines -o $(quote "$out")$extra"
    submit "$common --array=$array --output=$(quote "$logs/%x-%A_%a.log") --wrap=$(quote "$body")"
    exit 0
fi

case $tiles in '' | *[!0-9]*) die "--tiles N takes a whole number" ;; esac
[ -n "$frame" ] || frame=1
tdir=$out.tiles
mkdir -p "$tdir"
ext=${out##*.}
array="1-$tiles"
[ -z "$throttle" ] || array="$array%$throttle"
body="exec $L render $S --frame $frame --tile \$SLURM_ARRAY_TASK_ID/$tiles --no-overwrite --threads \$SLURM_CPUS_PER_TASK --progress lines -o $(quote "$tdir")/f####-t\$SLURM_ARRAY_TASK_ID-of-$tiles.$ext$extra"
id=$(submit "$common --array=$array --output=$(quote "$logs/%x-%A_%a.log") --wrap=$(quote "$body")")
echo "$id"
# Tile I of frame F is OUT.tiles/fFFFF-tI-of-N.ext (lucerna's #### naming).
merge="exec $L merge $(quote "$tdir")/f$(printf '%04d' "$frame")-t*-of-$tiles.$ext -o $(quote "$out")"
submit "--job-name=$(quote "$name-merge") --parsable --dependency=afterok:$id --output=$(quote "$logs/%x-%j.log")$extra_sbatch${partition:+ --partition=$(quote "$partition")} --wrap=$(quote "$merge")"
