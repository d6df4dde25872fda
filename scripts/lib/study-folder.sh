# Sourced by the study scripts (scripts/*.sh taking an OUT folder): their OUT is complete and from
# one run, or absent, and never replaces what a study script did not write (as afsmc's own --out,
# docs/outputs.md, "Its own folders only"). A study folder is marked by the file .afsmc-study.
#   study_folder FINAL  refuse (exit 2) if FINAL is a link, a file or a folder holding anything but
#                       a study's output; else set $out to a fresh staging folder beside FINAL,
#                       removed if the script fails or is interrupted
#   study_publish       replace FINAL by the staging folder; $out becomes FINAL

study_folder() {
  mkdir -p "$(dirname "$1")"
  study_final="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
  if [ -L "$study_final" ] || { [ -e "$study_final" ] && { [ ! -d "$study_final" ] ||
     { [ ! -f "$study_final/.afsmc-study" ] && [ -n "$(ls -A "$study_final")" ]; }; }; }; then
    echo "error: $study_final: exists and was not written by a study script; nothing written" \
         "(choose another OUT, or remove it yourself)" >&2
    exit 2
  fi
  study_staging="$(mktemp -d "$(dirname "$study_final")/.$(basename "$study_final").partial.XXXXXX")"
  chmod 755 "$study_staging"
  trap 'rm -rf -- "$study_staging"' EXIT
  trap 'exit 130' INT TERM
  : > "$study_staging/.afsmc-study"
  out="$study_staging"
}

study_publish() {
  if [ -e "$study_final" ]; then rm -rf -- "$study_final"; fi
  mv -- "$study_staging" "$study_final"
  trap - EXIT INT TERM
  out="$study_final"
}
