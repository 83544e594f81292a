#!/usr/bin/env python3
"""Lists the C++/CUDA functions longer than a limit (lines from the signature to the closing brace).

A brace scanner, not a parser: comments, string and character literals (raw strings included)
and preprocessor lines are blanked first; then every `{` is classified by the text before it at
its own nesting level (since the last `;`, `{` or `}` there):
  - namespace / class / struct / union / enum / extern "C" bodies are containers: scanned inside;
  - a header with `(` that is not an initializer (`= {`) is a function body: measured from the
    header's first line to its matching `}`; lambdas and local classes inside count toward it;
  - anything else (aggregate initializers, `= {`) is data: skipped.
A constructor's member initializer with braces (`a{1}`) splits its header: the body is then
measured from that brace's line, which can only under-count by the initializer list's lines.

Usage: function_lengths.py [--max N] PATH...   (directories are searched for .h/.cpp/.cu/.cuh)
Exit status 1 when a function is longer than N lines (default 80), so it can run as a test.
"""
import argparse
import os
import re
import sys

SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".cu", ".cuh")
CONTAINER = re.compile(r"^(template\s*<.*>\s*)?(inline\s+)?(namespace|class|struct|union|enum)\b|"
                       r'^extern\s*"\s*"\s*$', re.S)  # extern "C" (its literal blanked)


def blank(text):
    """`text` with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # a preprocessor line, with its continuations
            j = i
            while j < n and text[j] != "\n":
                j += 2 if text[j] == "\\" and j + 1 < n else 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c in " \t":
            out.append(c)
            i += 1
            continue
        line_start = c == "\n"
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and text.startswith('"', i + 1) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator: 1'000'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else " " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(first line, last line, header) of every function body at container level in `text`."""
    code = blank(text)
    found = []

    def line_of(pos):
        return code.count("\n", 0, pos) + 1

    def match(pos):
        """The position of the `}` matching the `{` at pos."""
        depth = 0
        for j in range(pos, len(code)):
            if code[j] == "{":
                depth += 1
            elif code[j] == "}":
                depth -= 1
                if depth == 0:
                    return j
        return len(code) - 1

    def scan(begin, end):
        start = begin  # where the current header begins
        i = begin
        while i < end:
            c = code[i]
            if c in ";}":
                start = i + 1
            elif c == "{":
                header = code[start:i].strip()
                close = match(i)
                if CONTAINER.match(header):
                    scan(i + 1, close)
                elif "(" in header and not re.search(r"=\s*$", header) and not header.startswith("="):
                    first = start + (len(code[start:i]) - len(code[start:i].lstrip()))
                    found.append((line_of(first), line_of(close), " ".join(header.split())))
                i = close
                start = close + 1
            i += 1

    scan(0, len(code))
    return found


SELF_TEST = r"""
#define BLOCK {  // a macro's brace is not code
namespace a { namespace {
constexpr int kTable[] = {
    1, 2, 3};
struct S {
    int x{1};
    S() : x{2} {}
    int Get() const { return x; }
};
}  // namespace
int F(int v) {
    const char* s = "}{";  // "{"
    const char c = '{';
    auto raw = R"x(} { )" )x";
    auto f = [](int q) {
        return q + 1'000;
    };
    /* } */
    if (v) {
        return f(v);
    }
    return 0;
}
template <class T>
T G(T t) noexcept {
    return t;
}
extern "C" {
void H() {}
}
}  // namespace a
"""
# (first line, last line, name) of each function above, by hand (line 1 is the empty first).
SELF_TEST_EXPECTED = [(8, 8, "S"), (9, 9, "Get"), (12, 24, "F"), (25, 28, "G"), (30, 30, "H")]


def self_test():
    found = functions(SELF_TEST)
    got = [(first, last) for first, last, _ in found]
    want = [(first, last) for first, last, _ in SELF_TEST_EXPECTED]
    # S() : x{2} {} splits at x{2}: the constructor's body is found from its header's line.
    if got != want:
        print(f"self-test FAILED: found {found}, expected lines {want}", file=sys.stderr)
        return 1
    print(f"self-test passed: {len(got)} functions at the expected lines")
    return 0


def sources(paths):
    for p in paths:
        if os.path.isdir(p):
            for root, _, files in os.walk(p):
                for f in sorted(files):
                    if f.endswith(SUFFIXES):
                        yield os.path.join(root, f)
        else:
            yield p


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max", type=int, default=80, help="longest allowed function, in lines")
    ap.add_argument("--top", type=int, default=0, help="also list the N longest functions")
    ap.add_argument("--self-test", action="store_true", help="check the scanner on known code")
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.paths:
        ap.error("give a PATH")
    rows = []
    for path in sorted(set(sources(a.paths))):
        with open(path, encoding="utf-8", errors="replace") as f:
            for first, last, header in functions(f.read()):
                rows.append((last - first + 1, path, first, header))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    for length, path, first, header in rows[: a.top]:
        print(f"{length:4d}  {path}:{first}  {header[:100]}")
    over = [r for r in rows if r[0] > a.max]
    for length, path, first, header in over:
        print(f"{path}:{first}: {length} lines (limit {a.max}): {header[:100]}", file=sys.stderr)
    print(f"{len(rows)} functions, {len(over)} over {a.max} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
