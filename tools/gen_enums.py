#!/usr/bin/env python3
"""Generate src/gl_enums.rs and tools/gl_functions.txt from include/GL/gl.h.

include/GL/gl.h is the single source of truth for enumerant values:
  * every `#define GL_NAME <hex or decimal>` becomes `pub const NAME: u32 = 0x....;`
    (GL_ prefix stripped; a name that would start with a digit keeps a
    leading underscore: GL_2D -> _2D, GL_4D_COLOR_TEXTURE -> _4D_COLOR_TEXTURE);
  * the GL_VERSION_x_y feature macros and the GL_<VENDOR>_<extension> name
    macros (vendor prefix then a lower-case name) are not enumerants and are
    skipped;
  * names with lower-case letters (GL_FLOAT_MAT2x3) keep their spelling and get
    #[allow(non_upper_case_globals)];
  * a name defined twice is emitted once (a conflicting value is an error).
Every `gl*` function declared in gl.h is listed, sorted, in tools/gl_functions.txt.

Usage: python3 tools/gen_enums.py   (paths are relative to the repository root,
which is found from this script's location).  Standard library only.
"""

import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEADER = os.path.join(ROOT, "include", "GL", "gl.h")
ENUMS_RS = os.path.join(ROOT, "src", "gl_enums.rs")
FUNCS_TXT = os.path.join(ROOT, "tools", "gl_functions.txt")

DEFINE_RE = re.compile(r"^\s*#\s*define\s+GL_([A-Za-z0-9_]+)\s+(0[xX][0-9A-Fa-f]+|[0-9]+)[uU]?\s*(?:/\*.*\*/\s*)?$")
VERSION_RE = re.compile(r"^VERSION_[0-9]+_[0-9]+$")
# GL_ARB_multitexture, GL_EXT_bgra, ...: vendor prefix, then a lower-case name.
EXTENSION_RE = re.compile(r"^[A-Z0-9]+_[a-z]")
FUNC_RE = re.compile(r"\b(gl[A-Z][A-Za-z0-9_]*)\s*\(")


def parse(text):
    enums = []  # (rust name, value) in header order
    seen = {}
    for lineno, line in enumerate(text.splitlines(), 1):
        m = DEFINE_RE.match(line)
        if not m:
            continue
        name, raw = m.group(1), m.group(2)
        if VERSION_RE.match(name) or EXTENSION_RE.match(name):
            continue
        value = int(raw, 0)
        if value > 0xFFFFFFFF:
            sys.exit("gl.h:%d: GL_%s does not fit in u32" % (lineno, name))
        if name in seen:
            if seen[name] != value:
                sys.exit("gl.h:%d: GL_%s redefined with a different value" % (lineno, name))
            continue
        seen[name] = value
        rust = "_" + name if name[0].isdigit() else name
        enums.append((rust, value))
    funcs = set()
    for line in text.splitlines():
        if line.lstrip().startswith("GLAPI"):
            m = FUNC_RE.search(line)
            if m:
                funcs.add(m.group(1))
    return enums, sorted(funcs)


def main():
    with open(HEADER) as f:
        text = f.read()
    enums, funcs = parse(text)
    out = [
        "// @generated from include/GL/gl.h by tools/gen_enums.py -- do not edit by hand.",
        "// Regenerate with: python3 tools/gen_enums.py",
        "//",
        "",
        "//! OpenGL enumerant values (GL 1.0 to 2.1 plus the legacy extension aliases",
        "//! declared in gl.h), with the `GL_` prefix removed: what the raw `Context` and",
        "//! `Cmd` take. Names that would begin with a digit keep a leading underscore",
        "//! (`GL_2D` is `_2D`). Generated from include/GL/gl.h by tools/gen_enums.py.",
        "",
    ]
    for name, value in enums:
        gl_name = "GL_" + (name[1:] if name[0] == "_" else name)
        out.append("/// `%s`" % gl_name)
        if name != name.upper():
            # GL_FLOAT_MAT2x3 and friends keep the spec's spelling.
            out.append("#[allow(non_upper_case_globals)]")
        out.append("pub const %s: u32 = 0x%04X;" % (name, value))
    os.makedirs(os.path.dirname(ENUMS_RS), exist_ok=True)
    with open(ENUMS_RS, "w") as f:
        f.write("\n".join(out) + "\n")
    with open(FUNCS_TXT, "w") as f:
        f.write("".join(fn + "\n" for fn in funcs))
    print("gen_enums: %d enumerants -> %s; %d functions -> %s"
          % (len(enums), os.path.relpath(ENUMS_RS, ROOT), len(funcs), os.path.relpath(FUNCS_TXT, ROOT)))


if __name__ == "__main__":
    main()
