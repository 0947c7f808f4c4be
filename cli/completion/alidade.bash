# bash completion for alidade (installed as
# share/bash-completion/completions/alidade): the sub-commands, each one's
# options, the values of --factorization, directories after --out and
# files for the positional arguments.

_alidade() {
  local cur prev command
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev="${COMP_WORDS[COMP_CWORD - 1]}"
  command="${COMP_WORDS[1]}"
  if [[ ${COMP_CWORD} -eq 1 ]]; then
    COMPREPLY=($(compgen -W "adjust check georeference simulate test compare explain bal import export --help --version" -- "${cur}"))
    return
  fi
  case "${prev}" in
    --out)
      COMPREPLY=($(compgen -d -- "${cur}"))
      return
      ;;
    --factorization)
      COMPREPLY=($(compgen -W "tree cholmod" -- "${cur}"))
      return
      ;;
    --threads | --iterations | --correction-tolerance | --alpha)
      return
      ;;
  esac
  local options="--help"
  case "${command}" in
    adjust) options="--out --threads --factorization --ray-fan --calibration --use --weighted --no-detail --help" ;;
    georeference) options="--out --calibration --use --weighted --help" ;;
    simulate) options="--out --help" ;;
    test | compare) options="--alpha --help" ;;
    bal) options="--threads --iterations --correction-tolerance --function-tolerance --start-lambda --covariance --factorization --help" ;;
  esac
  if [[ "${cur}" == -* ]]; then
    COMPREPLY=($(compgen -W "${options}" -- "${cur}"))
  else
    COMPREPLY=($(compgen -f -- "${cur}"))
  fi
}

complete -o filenames -F _alidade alidade
