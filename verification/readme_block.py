#!/usr/bin/python3
"""readme_block.py README.md NAME FILE [--no-stamp]  |  readme_block.py README.md NAME --copy-from DOC.md

 replace the text between the markers
<!-- NAME:begin --> and <!-- NAME:end --> in README.md by FILE's content, stamped with
the machine and the date, so that benchmark tables in the README are the measured ones."""
import datetime, os, platform, re, subprocess, sys


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    ncpu = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    gcc = subprocess.run(["gcc", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
    return "%s, %s cores, %s, gcc %s -O2" % (cpu, ncpu, platform.platform(terse=True), gcc)


def block(path, name):
    """the text between NAME's markers in the file at path"""
    m = re.search(r"<!-- %s:begin -->\n(.*?)\n?<!-- %s:end -->" % (re.escape(name), re.escape(name)),
                  open(path).read(), re.S)
    if not m:
        sys.exit("readme_block: no <!-- %s:begin/end --> markers in %s" % (name, path))
    return m.group(1).rstrip()


def main():
    args = [a for a in sys.argv[1:] if a != "--no-stamp"]
    if len(args) == 4 and args[2] == "--copy-from":
        # copy a block, stamp included, from another document (e.g. a directory README)
        readme, name, src = args[0], args[1], args[3]
        body = block(src, name)
        sys.argv.append("--no-stamp")
    else:
        readme, name, path = args[:3]
        body = open(path).read().rstrip()
    text = open(readme).read()
    stamp = "" if "--no-stamp" in sys.argv else "_Measured %s on %s, load average %.1f (1 min; the machine is shared)._\n\n" % (
        datetime.date.today().isoformat(), machine(), os.getloadavg()[0])
    pat = re.compile(r"(<!-- %s:begin -->\n)(?:.*?\n)?(<!-- %s:end -->)" % (re.escape(name), re.escape(name)), re.S)
    if not pat.search(text):
        sys.exit("readme_block: no <!-- %s:begin/end --> markers in %s" % (name, readme))
    text = pat.sub(lambda m: m.group(1) + stamp + body + "\n" + m.group(2), text)
    open(readme, "w").write(text)


if __name__ == "__main__":
    main()
