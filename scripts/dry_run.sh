# Sourced by the scripts that regenerate a document: sets dry=1 when
# ELBENCH_DRY_RUN asks for a dry run, as elbench reads it (docs/cli.md):
# 1, true, yes or on (any case) is one; 0, false, no, off or empty is none;
# anything else is refused (exit 2), as elbench refuses it.
dry_run_word=${ELBENCH_DRY_RUN:-0}
case "${dry_run_word,,}" in
  1|true|yes|on) dry=1 ;;
  0|false|no|off|"") dry=0 ;;
  *) echo "$0: ELBENCH_DRY_RUN: expected 1, true, yes or on (a dry run) or 0, false, no or off (none), got '$dry_run_word'" >&2
     exit 2 ;;
esac
