#!/usr/bin/python3
"""amalgamate.py: the whole of libcartumat as ONE C file (SQLite-style), for hosts that take a
single user-subroutine source (Abaqus: `abaqus job=... user=cartumat.c`).

    umat/amalgamate.py OUT.c GENERATED.c...     (make amalgamation: build/amalgamation/cartumat.c)

The file compiles alone with `cc -c -std=c11` (no include path, no generated files beside it):
the public header umat/cartumat.h is inlined once, every internal header where it is first
included, then every umat/*.c and the generated tables.  Internal linkage is the point: every
declaration of an internal header (functions and data objects) and the definitions of its data
objects are prefixed with CART_PRIVATE, which is `static` unless the includer defines it (the
project's own test build compiles with -DCART_PRIVATE= so that the white-box tests link against
the amalgamation too).  So a host that compiles the file gets exactly the names of cartumat.h as
globals.  Macros a .c file defines are #undef'd after it, as they would end with its own unit.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PUBLIC = "cartumat.h"
SKIP_C = {"gen_gauss.c"}          # a build-time generator, not part of the library
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
DEFINE = re.compile(r"^\s*#\s*define\s+([A-Za-z_][A-Za-z_0-9]*)")
# a file-scope declaration in an internal header: starts in column 0 with a type word
DECL_START = re.compile(r"^(?!typedef\b|static\b|enum\b|struct\b[^;(]*\{|union\b|#|/\*|\*|\}|extern\s+\"C\")"
                        r"(extern\s+)?(const\s+)?(unsigned\s+|signed\s+)?[A-Za-z_][A-Za-z_0-9]*[\s*]")
EXTERN_DATA = re.compile(r"^extern\s+(.*?)([A-Za-z_][A-Za-z_0-9]*)\s*(\[[^\]]*\])*\s*[,;]")


def fail(msg):
    sys.stderr.write("amalgamate.py: %s\n" % msg)
    sys.exit(2)


class Amalgam:
    def __init__(self, gen_dirs):
        self.out = []
        self.seen = set()
        self.data_names = set()      # extern data objects of internal headers
        self.gen_dirs = gen_dirs

    def find(self, name, near):
        for d in [near, HERE] + self.gen_dirs:
            p = os.path.join(d, name)
            if os.path.exists(p):
                return p
        fail("cannot find \"%s\" (included from %s)" % (name, near))

    def header(self, path):
        name = os.path.basename(path)
        if name in self.seen:
            return
        self.seen.add(name)
        private = name != PUBLIC
        self.out.append("/* ---- umat/%s%s ---- */\n" % (name, "" if private else " (public)"))
        depth = 0          # brace depth: only file-scope lines are declarations
        in_comment = False
        for line in open(path, encoding="utf-8"):
            m = INCLUDE.match(line)
            if m:
                self.header(self.find(m.group(1), os.path.dirname(path)))
                continue
            stripped = line.lstrip()
            if private and depth == 0 and not in_comment and DECL_START.match(line) \
                    and not stripped.startswith("return"):
                d = EXTERN_DATA.match(line)
                if d:
                    # every name of "extern const T a, b;" or "extern const T a[6], b[6];"
                    decl = line.split("extern", 1)[1]
                    for nm in re.findall(r"([A-Za-z_][A-Za-z_0-9]*)\s*(?:\[[^\]]*\])*\s*(?=[,;])", decl):
                        self.data_names.add(nm)
                    line = "CART_PRIVATE " + line.split("extern", 1)[1].lstrip()
                else:
                    line = "CART_PRIVATE " + line
            # track comments and braces (enough for our headers: no braces in strings)
            code = re.sub(r"/\*.*?\*/", "", line)
            if in_comment:
                if "*/" in code:
                    in_comment = False
                    code = code.split("*/", 1)[1]
                else:
                    code = ""
            if "/*" in code:
                in_comment = True
                code = code.split("/*", 1)[0]
            depth += code.count("{") - code.count("}")
            self.out.append(line)
        self.out.append("\n")

    def source(self, path):
        name = os.path.basename(path)
        self.out.append("/* ---- %s ---- */\n" % os.path.relpath(path, os.path.dirname(HERE)))
        defined = []
        for line in open(path, encoding="utf-8"):
            m = INCLUDE.match(line)
            if m:
                self.header(self.find(m.group(1), os.path.dirname(path)))
                continue
            d = DEFINE.match(line)
            if d:
                defined.append(d.group(1))
            for nm in self.data_names:
                # the definition of an internal data object: give it the same linkage
                if re.match(r"^(const\s+)?[A-Za-z_][A-Za-z_0-9 ]*\s\**%s\s*(\[[^\]]*\])*\s*=" % re.escape(nm), line) \
                        or re.match(r"^const\s+[A-Za-z_ ]+\s%s\s*(\[[^\]]*\])*\s*=" % re.escape(nm), line):
                    line = "CART_PRIVATE " + line
                    break
            self.out.append(line)
        for m in defined:
            self.out.append("#undef %s\n" % m)
        self.out.append("\n")
        if name in self.seen:
            fail("%s included twice" % name)


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) >= 2 else 2
    out_path, gen = sys.argv[1], sys.argv[2:]
    a = Amalgam([os.path.dirname(os.path.abspath(g)) for g in gen])
    a.out.append("/* cartumat.c: libcartumat in one file, generated by umat/amalgamate.py from the\n"
                 " * sources of this repository.  Do not edit: change umat/ and run `make amalgamation`.\n"
                 " * Compile alone: cc -c -std=c11 -O2 cartumat.c (Abaqus: user=cartumat.c).  Globals:\n"
                 " * the names of cartumat.h only (umat_, umatht_, cart_*). */\n"
                 "#ifndef _DEFAULT_SOURCE\n#define _DEFAULT_SOURCE 1   /* M_PI, POSIX threads */\n#endif\n"
                 "#ifndef CART_PRIVATE\n"
                 "#if defined(__GNUC__)   /* some internal helpers serve only the project's own tools */\n"
                 "#define CART_PRIVATE static __attribute__((unused))\n#else\n#define CART_PRIVATE static\n#endif\n"
                 "#endif\n\n")
    a.header(os.path.join(HERE, PUBLIC))
    # internal headers first (in name order), so every data name is known before the sources
    for h in sorted(f for f in os.listdir(HERE) if f.endswith(".h")):
        a.header(os.path.join(HERE, h))
    for c in sorted(f for f in os.listdir(HERE) if f.endswith(".c") and f not in SKIP_C):
        a.source(os.path.join(HERE, c))
    for g in gen:
        a.source(os.path.abspath(g))
    tmp = out_path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.writelines(a.out)
    os.replace(tmp, out_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
