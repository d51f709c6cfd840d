#!/usr/bin/python3
"""The bash completion and the man page's subcommand sections, read from the binary's own help.

Usage: cli_reference.py bash-completion ROTVIZ OUT
       cli_reference.py man-include ROTVIZ OUT

Both come from running `ROTVIZ --help` and `ROTVIZ SUBCOMMAND --help` (CLI11's help text), so a
subcommand or option added to the program appears in both at the next build with no list to
keep. The build runs this (CMakeLists.txt, after linking rotviz); help2man turns `--help` and
`--version` into the man page and reads the man-include output for the subcommand sections.

CLI11 help, as parsed here: a section heading is a line ending in ':' with no indent
("Options:", "Positionals:", "Subcommands:"); an entry is a line indented by two spaces, its
names before the first run of two spaces, its description after; a deeper-indented line goes on
the description above. An option's names are comma-separated ("-o,--out"); a second word in
upper case (TEXT, INT, FLOAT, UINT, ...) means it takes a value, ":{a,b}" lists its choices.
"""
import os
import re
import subprocess
import sys

ENTRY = re.compile(r"^  (\S(?:.*?\S)?)(?:\s{2,}(.*))?$")


class HelpError(Exception):
    pass


def help_text(rotviz, *args):
    p = subprocess.run([rotviz, *args, "--help"], capture_output=True, text=True, timeout=60)
    if p.returncode != 0 or "Usage" not in p.stdout:
        raise HelpError(f"{rotviz} {' '.join(args)} --help exited {p.returncode}: {p.stderr}")
    return p.stdout


def parse(text):
    """{'description': str, 'usage': str, sections: {heading: [(names, description)]}}."""
    lines = text.splitlines()
    result = {"description": "", "usage": "", "sections": {}}
    section = None
    for line in lines:
        if line.startswith("Usage:"):
            # argv[0] as run (a build path) becomes the installed name
            result["usage"] = re.sub(r"^\S*/", "", line[len("Usage:"):].strip())
        elif line and not line.startswith(" ") and line.endswith(":"):
            section = line[:-1].strip()
            result["sections"].setdefault(section, [])
        elif section is None:
            if line.strip():
                result["description"] += line.strip() + " "
        elif line.startswith("   ") and result["sections"][section]:
            names, description = result["sections"][section][-1]
            result["sections"][section][-1] = (names, (description + " " + line.strip()).strip())
        else:
            m = ENTRY.match(line)
            if m:
                result["sections"][section].append((m.group(1), (m.group(2) or "").strip()))
    result["description"] = result["description"].strip()
    return result


def option_spec(names):
    """("-o,--out TEXT") -> (['-o', '--out'], takes_value, [choices]).

    After the names CLI11 writes the value's type (TEXT, INT, NAME=VALUE, FIG.png, with
    "=DEFAULT", ":{a,b}" choices or ":INT in [1 - 4]" ranges), then notes such as
    "Excludes: ..." or "Needs: ..."; a flag has no type, only notes.
    """
    words = names.split()
    flags = [n for n in words[0].split(",") if n.startswith("-")]
    kind = words[1] if len(words) > 1 and not words[1].endswith(":") else ""
    kind = "" if kind in ("REQUIRED", "...") else kind
    choices = []
    m = re.search(r":\{([^}]*)\}", kind)
    if m:
        choices = [c.strip() for c in m.group(1).split(",") if c.strip()]
    return flags, bool(kind), choices


def read_cli(rotviz):
    root = parse(help_text(rotviz))
    subcommands = []
    for names, description in root["sections"].get("Subcommands", []):
        name = names.split()[0]
        subcommands.append((name, description, parse(help_text(rotviz, name))))
    if not subcommands:
        raise HelpError(f"{rotviz} --help lists no subcommands")
    return root, subcommands


def shell_words(words):
    for w in words:
        if not re.fullmatch(r"[A-Za-z0-9_.:+=/-]+", w):
            raise HelpError(f"cannot put {w!r} into the completion script")
    return " ".join(words)


def bash_completion(rotviz):
    root, subcommands = read_cli(rotviz)
    root_options = []
    for names, _ in root["sections"].get("Options", []):
        root_options += option_spec(names)[0]
    cases = []
    for name, _, sub in subcommands:
        options, valued, choice_cases = [], [], []
        for names, _ in sub["sections"].get("Options", []):
            flags, takes_value, choices = option_spec(names)
            options += flags
            if takes_value:
                valued += flags
            if choices:
                choice_cases.append(f"        {'|'.join(flags)}) words={shell_words(choices)!r} ;;")
        positionals = sub["sections"].get("Positionals", [])
        presets = any("preset" in d.lower() or "preset" in n.lower() for n, d in positionals)
        cases.append("\n".join([
            f"    {name})",
            f"      options={shell_words(options)!r}",
            f"      valued={shell_words(valued)!r}",
            f"      presets={'1' if presets else ''}",
            "      case $prev in",
            *choice_cases,
            "      esac",
            "      ;;",
        ]))
    return f"""# bash completion for rotviz. Generated by tools/cli_reference.py from `rotviz --help` and
# every `rotviz SUBCOMMAND --help` at build time; do not edit.
_rotviz() {{
  local cur=${{COMP_WORDS[COMP_CWORD]}} prev=${{COMP_WORDS[COMP_CWORD-1]}}
  local subcommands={shell_words([s[0] for s in subcommands])!r}
  local sub="" i options="" valued="" presets="" words=""
  for ((i = 1; i < COMP_CWORD; i++)); do
    if [[ " $subcommands " == *" ${{COMP_WORDS[i]}} "* ]]; then
      sub=${{COMP_WORDS[i]}}
      break
    fi
  done
  if [[ -z $sub ]]; then
    COMPREPLY=($(compgen -W "$subcommands {shell_words(root_options)}" -- "$cur"))
    return
  fi
  case $sub in
{chr(10).join(cases)}
  esac
  if [[ -n $words ]]; then
    COMPREPLY=($(compgen -W "$words" -- "$cur"))
  elif [[ " $valued " == *" $prev "* ]]; then
    compopt -o filenames 2>/dev/null
    COMPREPLY=($(compgen -f -- "$cur"))
  elif [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$options" -- "$cur"))
  else
    compopt -o filenames 2>/dev/null
    COMPREPLY=($(compgen -f -- "$cur"))
    if [[ -n $presets ]]; then
      COMPREPLY+=($(compgen -W "$("${{COMP_WORDS[0]}}" list 2>/dev/null | cut -d' ' -f1)" -- "$cur"))
    fi
  fi
}}
complete -F _rotviz rotviz
"""


def roff(text):
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\\&" + text if text.startswith((".", "'")) else text


def man_include(rotviz):
    _, subcommands = read_cli(rotviz)
    out = ["[SUBCOMMANDS]"]
    for name, description, sub in subcommands:
        out.append(f'.SS "{roff(sub["usage"])}"')
        out.append(roff(sub["description"] or description))
        for heading in ("Positionals", "Options"):
            for names, text in sub["sections"].get(heading, []):
                if names.startswith("-h,--help"):
                    continue
                out += [".TP", f"\\fB{roff(names)}\\fR", roff(text)]
    out += ["[SEE ALSO]",
            "The reference, one page per topic, is in the docs/ folder of the source tree:",
            "docs/cli.md (every subcommand and flag), docs/scene-format.md (writing a scene),",
            "docs/animations.md (sequences and videos), docs/convert.md (the conventions)."]
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 4 or argv[1] not in ("bash-completion", "man-include"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    kind, rotviz, out = argv[1:]
    try:
        text = bash_completion(rotviz) if kind == "bash-completion" else man_include(rotviz)
    except (HelpError, subprocess.TimeoutExpired) as e:
        print(f"cli_reference.py: {e}", file=sys.stderr)
        return 1
    with open(out + ".tmp", "w") as f:
        f.write(text)
    os.replace(out + ".tmp", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
