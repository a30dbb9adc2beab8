#!/usr/bin/env python3
"""The README's command-line section against the commands' generated --help.

    readme_help.py BICS README.md

Every command `bics help` lists must appear in the section, every command the section names
must exist, and every option the section gives a command (--name or -o) must be one of the
options of that command's --help (for `bics accuracy STUDY`, the study's); so must the options
in `bics help`'s synopses. Exits 1, naming each
mismatch, otherwise 0.
"""
import re
import subprocess
import sys


def run(bics, *args):
    p = subprocess.run([bics, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAILED: bics {' '.join(args)} exited with {p.returncode}:\n{p.stdout}{p.stderr}")
    return p.stdout


def options_of(help_text):
    return set(re.findall(r"(?<![\w-])(--[a-z][\w-]*|-[a-zA-Z])\b", help_text))


def main():
    bics, readme = sys.argv[1], sys.argv[2]
    text = open(readme).read()
    m = re.search(r"^## Command line\n(.*?)^## ", text, re.S | re.M)
    if not m:
        sys.exit("FAILED: README.md has no '## Command line' section")
    # the section's commands: an indented line beginning with bics, and its continuation lines
    entries = []
    for line in m.group(1).splitlines():
        if not line.startswith("    "):
            continue
        words = line.split()
        if words[0] == "bics":
            entries.append([words[1], line])
            if len(words) > 3 and words[2] == "|":  # bics version | help
                entries.append([words[3], ""])
        elif entries:
            entries[-1][1] += " " + line
    fails = []
    usage = run(bics, "help")
    listed = re.findall(r"^  ([a-z]+) ", usage, re.M)
    named = {e[0] for e in entries}
    for c in listed:
        if c not in named:
            fails.append(f"`bics help` lists {c}, the README does not")
    helps = {}
    for cmd, line in entries:
        if cmd not in listed:
            fails.append(f"the README names `bics {cmd}`, which `bics help` does not list")
            continue
        key = [cmd]
        if cmd == "accuracy":
            key.append(line.split()[2])
        k = " ".join(key)
        if k not in helps:
            helps[k] = options_of(run(bics, *key, "--help")) if cmd not in ("version", "help") else set()
        # the options the README gives, in the synopsis and in its description text
        for opt in sorted(options_of(line)):
            if opt not in helps[k]:
                fails.append(f"the README gives `bics {k}` the option {opt}, which `bics {k} --help` lacks")
    # the synopses of `bics help` name only options of the commands' --help
    for cmd, synopsis in re.findall(r"^  ([a-z]+) (.*)$", usage, re.M):
        if cmd in ("version", "help"):
            continue
        own = options_of(run(bics, cmd, "--help"))
        for opt in sorted(options_of(synopsis)):
            if opt not in own:
                fails.append(f"`bics help` gives {cmd} the option {opt}, which `bics {cmd} --help` lacks")
    for f in fails:
        print("FAILED:", f)
    if fails:
        sys.exit(1)
    print(f"readme-help: {len(entries)} README lines, {len(helps)} commands' --help: every option matches")


main()
