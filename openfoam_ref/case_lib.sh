# Shell helpers of the case scripts, sourced by CASE/run_case.sh after it has set CASE_LABEL
# (the prefix of its progress lines).
#   step MSG...            progress line "[hh:mm:ss] CASE_LABEL: MSG"
#   run_tool LOG CMD...    run CMD with its output in LOG; on failure name CMD and LOG, show
#                          the log's tail and exit 1
#   fresh_case WORK TPL    empty WORK and copy the case template TPL into it
#   resume_case WORK MARK TEND TPL
#                          with --resume (RESUME=1) and MARK present: continue in WORK to
#                          endTime TEND (return 0); otherwise set WORK up afresh from TPL
#                          (return 1: the caller fills it in)
#   check_filled DIR...    exit 1 if a template placeholder (@NAME@) is left in DIR
#   next_log APP           the first free log name log.APP.<n> (one per run or restart)

step() { echo "[$(date -u +%H:%M:%S)] $CASE_LABEL: $*"; }

run_tool() {
    local log="$1"; shift
    if ! "$@" > "$log" 2>&1; then
        echo "run_case.sh: '$*' failed, see $log" >&2; tail -n 30 "$log" >&2; exit 1
    fi
}

fresh_case() {
    rm -rf "$1"; mkdir -p "$1"
    cp -r "$2/." "$1/"
}

resume_case() {
    if [ "$RESUME" = 1 ] && [ -e "$2" ]; then
        step "resuming in $1"
        sed -i "s/^endTime .*/endTime         $3;/" "$1/system/controlDict"
        return 0
    fi
    [ "$RESUME" = 1 ] && step "nothing to resume, starting afresh"
    step "setting up $1"
    fresh_case "$1" "$4"
    return 1
}

check_filled() {
    if grep -rq '@[A-Z_]*@' "$@"; then
        echo "run_case.sh: unfilled placeholder in the case" >&2; grep -rn '@[A-Z_]*@' "$@" >&2; exit 1
    fi
}

next_log() {
    local n=1
    while [ -e "log.$1.$n" ]; do n=$((n + 1)); done
    echo "log.$1.$n"
}
