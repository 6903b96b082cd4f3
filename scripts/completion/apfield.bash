# bash completion for apfield (installed as share/bash-completion/completions/apfield).
# The subcommands, their options and what each option takes are read from the program's own
# --help, so that completion cannot fall behind the program: a metavariable DIR completes
# folders, FILE, PNG and CSV files (PNG and CSV by extension), a|b one of its words; a positional
# scenario completes *.yaml and *.yml files.

# _apfield_subcommands PROGRAM: the names under "Subcommands:" in PROGRAM --help.
_apfield_subcommands() {
  "$1" --help 2>/dev/null | sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p'
}

# _apfield_options HELP: each option of a subcommand's --help text as "NAME METAVAR" (METAVAR
# empty for a flag), one a line.
_apfield_options() {
  sed -n 's/^  \(-[a-z],\)\{0,1\}\(--[a-z][a-z0-9-]*\)\( \([^ ]*\)\)\{0,1\}\( .*\)\{0,1\}$/\2 \4/p' <<<"$1"
}

# _apfield_files PATTERN: COMPREPLY gets the folders and the files matching PATTERN (extglob)
# that start with $cur. compopt fails outside a completion (as in the test), which is harmless.
_apfield_files() {
  local IFS=$'\n'
  COMPREPLY=($(compgen -d -- "$cur") $(compgen -f -X "!$1" -- "$cur"))
  compopt -o filenames 2>/dev/null || true
  return 0
}

# _apfield_value METAVAR: COMPREPLY gets what an option with that metavariable takes.
_apfield_value() {
  case $1 in
    DIR) COMPREPLY=($(compgen -d -- "$cur")); compopt -o filenames 2>/dev/null || true ;;
    PNG) _apfield_files '*.png' ;;
    FILE) _apfield_files '*' ;;
    *'|'*) COMPREPLY=($(compgen -W "${1//|/ }" -- "$cur")) ;;
    *) COMPREPLY=() ;;
  esac
}

# _apfield_positional HELP: COMPREPLY gets the files the subcommand's positionals name, by the
# types its --help gives them.
_apfield_positional() {
  local positionals
  positionals=$(sed -n '/^Positionals:/,/^$/p' <<<"$1")
  local extensions=()
  [[ $positionals == *' FILE '* ]] && extensions+=(yaml yml)
  [[ $positionals == *' PNG '* ]] && extensions+=(png)
  [[ $positionals == *' CSV'* ]] && extensions+=(csv)
  ((${#extensions[@]})) || return 0
  local IFS='|'
  _apfield_files "*.@(${extensions[*]})"
}

_apfield() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  local program=${COMP_WORDS[0]} subcommand="" i
  shopt -s extglob
  COMPREPLY=()
  for ((i = 1; i < COMP_CWORD; i++)); do
    if [[ ${COMP_WORDS[i]} != -* ]]; then
      subcommand=${COMP_WORDS[i]}
      break
    fi
  done
  if [[ -z $subcommand ]]; then
    COMPREPLY=($(compgen -W "$(_apfield_subcommands "$program") --help --version" -- "$cur"))
    return 0
  fi
  local help options name metavar
  help=$("$program" "$subcommand" --help 2>/dev/null)
  options=$(_apfield_options "$help")
  if [[ $prev == --* ]]; then
    while read -r name metavar; do
      if [[ $name == "$prev" && -n $metavar ]]; then
        _apfield_value "$metavar"
        return 0
      fi
    done <<<"$options"
  fi
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(cut -d' ' -f1 <<<"$options")" -- "$cur"))
    return 0
  fi
  _apfield_positional "$help"
}

complete -F _apfield apfield
