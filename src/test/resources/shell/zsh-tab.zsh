# Presses TAB in an interactive zsh on a pseudo-terminal (zsh/zpty), with the completion folder $1 on its fpath, and
# waits until the line shows the completed word. Prints ok-render and ok-chain; ShellFilesTest runs it.
zmodload zsh/zpty
check() {
  zpty z 'zsh -f -i'
  zpty -w z "fpath=('$dir' \$fpath); autoload -U compinit; compinit -u -D; PS1='PROMPT> '; print READY"
  zpty -r -m z line '*READY*' || return 3
  zpty -r -m z line '*PROMPT> *' || return 4
  zpty -w -n z "$1"$'\t'
  zpty -r -m z line "$2"; local ok=$?
  zpty -d z
  return $ok
}
dir=$1
check 'treps ren' '*treps render*' && print ok-render
check 'treps build --ch' '*treps build --chain*' && print ok-chain
