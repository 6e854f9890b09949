"""GDScript read as the convention checks need it: each line's code apart
from its comment, statements (one wrapped over several lines joined into
one), and functions with their doc comment, signature and body. A string's
contents never count as code: they are blanked, and kept apart."""
import re

FUNC = re.compile(r"^\s*(static\s+)?func\s+(\w+)\s*\(")
BLANK = "s"


def split_line(line, in_string=None):
    """(code, comment, state) of one physical line: code with every string's
    contents blanked (its quotes kept), the comment's text after '#' (None
    without one), the literals' contents, and the string still open at the
    line's end (a triple quote), for the next line."""
    code, literals, current = [], [], []
    quote = in_string
    i = 0
    while i < len(line):
        ch = line[i]
        if quote:
            if ch == "\\" and i + 1 < len(line):
                current.append(line[i:i + 2])
                code.append(BLANK * 2)
                i += 2
                continue
            if line.startswith(quote, i):
                code.append(quote)
                literals.append("".join(current))
                current = []
                i += len(quote)
                quote = None
                continue
            current.append(ch)
            code.append(BLANK)
            i += 1
            continue
        if ch == "#":
            return "".join(code), line[i + 1:], literals, None
        if ch in "\"'":
            quote = ch * 3 if line.startswith(ch * 3, i) else ch
            code.append(quote)
            i += len(quote)
            continue
        code.append(ch)
        i += 1
    if quote:
        literals.append("".join(current))
    return "".join(code), None, literals, quote if quote and len(quote) == 3 else None


class Statement:
    """One statement: its first line (1-based), indent (tabs, or four spaces
    each), code (strings blanked, lines joined with a space) and the
    contents of its string literals."""

    def __init__(self, line, indent, code, literals):
        self.line = line
        self.indent = indent
        self.code = code
        self.literals = literals

    def __repr__(self):
        return "Statement(%d, %r)" % (self.line, self.code)


class Function:
    """A function: name, whether static, parameters' text, return type ("" when
    none is declared), its doc comment (the ## lines right above it, joined)
    and the statements of its body."""

    def __init__(self, name, line, end, params, returns, doc, body):
        self.name = name
        self.line = line
        self.end = end
        self.params = params
        self.returns = returns
        self.doc = doc
        self.body = body

    @property
    def public(self):
        return not self.name.startswith("_")

    def returns_of(self):
        """The expressions of the body's return statements, each with its literals."""
        out = []
        for s in self.body:
            m = re.match(r"\s*return\b\s*(.*)$", s.code)
            if m:
                out.append((m.group(1).strip(), s.literals))
        return out


class Source:
    """One GDScript file: its lines, comments (line, text, whether a ## doc
    comment), statements and functions."""

    def __init__(self, path, text):
        self.path = path
        self.lines = text.splitlines()
        self.comments = []
        self.statements = []
        self._read()
        self.functions = self._functions()

    def _read(self):
        pending, depth, state = None, 0, None
        for number, line in enumerate(self.lines, 1):
            code, comment, literals, state = split_line(line, state)
            if comment is not None:
                self.comments.append((number, comment.lstrip("#").strip(), comment.startswith("#")))
            if pending is None:
                if not code.strip():
                    continue
                stripped = code.lstrip("\t ")
                lead = code[:len(code) - len(stripped)]
                indent = lead.count("\t") + lead.count(" ") // 4
                pending = Statement(number, indent, code.strip(), list(literals))
            else:
                pending.code += " " + code.strip()
                pending.literals.extend(literals)
            depth += _depth_change(code)
            if depth <= 0 and state is None and not code.rstrip().endswith("\\"):
                self.statements.append(pending)
                pending, depth = None, 0
        if pending is not None:
            self.statements.append(pending)

    def _doc_above(self, line):
        doc = []
        i = line - 2
        while i >= 0:
            text = self.lines[i].strip()
            if text.startswith("##"):
                doc.insert(0, text[2:].strip())
            elif not text.startswith("@"):
                break
            i -= 1
        return " ".join(doc)

    def _functions(self):
        out = []
        for index, s in enumerate(self.statements):
            m = FUNC.match(s.code)
            if not m:
                continue
            params, rest = _signature(s.code[m.end() - 1:])
            ret = re.match(r"\s*->\s*([^:]+?)\s*:(.*)$", rest)
            returns = ret.group(1) if ret else ""
            inline = (ret.group(2) if ret else rest.split(":", 1)[-1]).strip()
            body, end = [], len(self.lines)
            if inline:
                body.append(Statement(s.line, s.indent + 1, inline, s.literals))
            for t in self.statements[index + 1:]:
                if t.indent <= s.indent:
                    end = t.line - 1
                    break
                body.append(t)
            doc = self._doc_above(s.line)
            out.append(Function(m.group(2), s.line, end, params, returns, doc, body))
        return out

    def function_at(self, line):
        """The name of the innermost function whose lines hold line, or "" at the top level."""
        name = ""
        for f in self.functions:
            if f.line <= line <= f.end:
                name = f.name
        return name


def _depth_change(code):
    return sum(code.count(c) for c in "([{") - sum(code.count(c) for c in ")]}")


def _signature(text):
    """(parameters' text, the rest after the closing parenthesis) of text
    starting at a function's opening parenthesis."""
    depth = 0
    for i, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth == 0:
                return text[1:i], text[i + 1:]
    return text[1:], ""
