# Sourced by the run scripts under data/: the values of a case file
# (data/cases/*.ini), so that a script takes the paper's Phi and grain
# counts from the one copy there (tests/data_case_files_test.cpp ties those to
# analysis/paper_cases.cpp) instead of writing them again.
#
#   ini_value FILE SECTION.KEY    e.g. ini_value data/cases/phi073_mu028.ini case.nominal_Phi

ini_value() {
  local file=$1 section=${2%%.*} key=${2#*.}
  awk -v section="$section" -v key="$key" '
    /^[ \t]*\[/ { gsub(/[][ \t]/, ""); in_section = ($0 == section); next }
    in_section && $0 ~ "^[ \t]*" key "[ \t]*=" { sub(/^[^=]*=[ \t]*/, ""); sub(/[ \t]*(#.*)?$/, ""); print; found = 1; exit }
    END { if (!found) exit 1 }' "$file" || { echo "ini_value: no $2 in $file" >&2; return 1; }
}
