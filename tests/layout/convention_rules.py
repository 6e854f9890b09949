"""The project's error convention and comment rules as functions over a
file's text: each gives the violations it finds, as (rule, function or "",
line, what). The rules, in the words of docs/ARCHITECTURE.md and the
developers' guide:

- sentence: a public function that can fail returns a DragimationOutcome or
  an Error, not a String that is "" when all is well and a sentence when not
  (also one that passes such a sentence on, its doc saying "" is the good
  case);
- out_parameter: nor does it write why it failed into a container it was given;
- error_state: nor keeps why in the object for a get_error() to read (the
  native classes' way, not the GDScript side's);
- rewrite: nothing adds to or rewrites a message: no outcome's message built
  into a new string with + or %, no `.message =` outside the outcome's own
  file; a boundary composes the line it says;
- report: push_error and printerr only at a named boundary;
- issue_number: no issue numbers in code comments;
- figure: no benchmark figures in doc comments (timings in ms, ns or us, "N x
  faster", a benchmark's frames); they go in the docs.
"""
import re

import gdscript_source

OUTCOME_FILE = "addons/dragimation/common/dragimation_outcome.gd"
# Two words of letters inside one literal: a sentence, not a path or a format.
SENTENCE = re.compile(r"[A-Za-z']{2,}\s+[A-Za-z']{2,}")
CONTAINER = re.compile(r"^(Array(\[.*\])?|Packed\w+Array|Dictionary)$")
REPORT = re.compile(r"\b(push_error|printerr)\s*\(")
MESSAGE = re.compile(r"\.message\b(?!\s*\()")
ASSIGNED = re.compile(r"\.message\s*\+?=(?!=)")
ISSUE = re.compile(r"\bissues?\s*#?\d+|#\d+\s+items?\b", re.I)
TIMING = re.compile(r"\d(\.\d+)?\s*(ms|ns|us|µs|μs)\b")
SPEEDUP = re.compile(r"\d(\.\d+)?\s*(x|×|times)\s+(faster|slower|quicker)\b", re.I)
BENCHMARK = re.compile(r"\bbenchmark|\bquality\.json|\bresults\.json", re.I)
MEASURED = re.compile(r"\d\.\d+\s*frames?\b")


def _is_empty_string(expression):
    return expression == '""' or re.search(r'^""\s+if\b|\belse\s+""$', expression) is not None


def _says_a_sentence(expression, literals):
    return any(SENTENCE.search(text) for text in literals) and '"' in expression


def _is_a_sentence_passed_on(expression, failing):
    """Whether expression is a call of a function known to give a sentence, or a message."""
    call = re.match(r"^([\w.]+\.)?(\w+)\s*\(", expression)
    return (call is not None and call.group(2) in failing) or MESSAGE.search(expression) is not None


def _doc_says_empty_is_fine(doc):
    return '""' in doc


def sentence_results(source, failing=frozenset()):
    """Public String functions that give "" or a sentence; failing: names of
    functions already known to give one (a function that returns their
    result passes the sentence on)."""
    found = []
    for f in source.functions:
        if not f.public or f.returns != "String":
            continue
        returns = f.returns_of()
        empty = any(_is_empty_string(e) for e, _ in returns)
        sentence = any(_says_a_sentence(e, lits) for e, lits in returns)
        if empty and sentence:
            found.append(("sentence", f.name, f.line, "returns \"\" or a sentence"))
            continue
        # What each local variable is given, so that `return problem` is
        # read as what problem holds.
        given = {}
        for s in f.body:
            m = re.match(r"^(var\s+)?(\w+)\s*(:\s*\w+\s*)?=(?!=)\s*(.+)$", s.code)
            if m:
                given.setdefault(m.group(2), []).append(m.group(4))
        passes_on = any(
            _is_a_sentence_passed_on(e, failing)
            or any(_is_a_sentence_passed_on(g, failing) for g in given.get(e, []))
            for e, _ in returns
        )
        if passes_on and _doc_says_empty_is_fine(f.doc):
            found.append(("sentence", f.name, f.line, "passes on a sentence that is \"\" when all is well"))
    return found


def out_parameters(source):
    """Public functions that write a sentence into a container parameter."""
    found = []
    for f in source.functions:
        if not f.public:
            continue
        names = []
        for param in _split_params(f.params):
            m = re.match(r"^(\w+)\s*:\s*([^=]+?)\s*(=.*)?$", param)
            if m and CONTAINER.match(m.group(2).strip()):
                names.append(m.group(1))
        for s in f.body:
            for name in names:
                written = re.search(r"\b%s\s*(\.(append|push_back|push_front|insert)\s*\(|\[[^\]]*\]\s*=(?!=))"
                                    % re.escape(name), s.code)
                if written and any(SENTENCE.search(text) for text in s.literals):
                    found.append(("out_parameter", f.name, s.line, "writes why it failed into %s" % name))
    return found


def error_states(source):
    """Public get_error()/get_error_message() functions of a GDScript class."""
    return [("error_state", f.name, f.line, "keeps why it failed for %s() to read" % f.name)
            for f in source.functions
            if f.name in ("get_error", "get_error_message", "get_last_error") and f.returns == "String"]


def rewrites(source, boundary):
    """Messages built into new strings (outside a boundary) or assigned to
    (outside the outcome's own file)."""
    found = []
    for s in source.statements:
        if ASSIGNED.search(s.code) and source.path != OUTCOME_FILE:
            found.append(("rewrite", source.function_at(s.line), s.line, "assigns a message"))
            continue
        if boundary:
            continue
        for m in MESSAGE.finditer(s.code):
            if _built_into_a_string(s.code, m.start(), m.end()):
                found.append(("rewrite", source.function_at(s.line), s.line, "builds a message into a new one"))
                break
    return found


def reports(source, boundary):
    """push_error or printerr outside a boundary."""
    if boundary:
        return []
    return [("report", source.function_at(s.line), s.line, "reports with %s" % m.group(1))
            for s in source.statements for m in [REPORT.search(s.code)] if m]


def issue_numbers(comments):
    """Comments (line, text) naming an issue by number."""
    return [("issue_number", "", line, m.group(0)) for line, text in comments for m in [ISSUE.search(text)] if m]


def figures(source):
    """Doc comments (## lines, a block of them read together) that carry a
    benchmark's figures."""
    found = []
    for block in _doc_blocks(source.comments):
        text = " ".join(t for _, t in block)
        for line, t in block:
            m = TIMING.search(t) or SPEEDUP.search(t) or (BENCHMARK.search(text) and MEASURED.search(t))
            if m:
                found.append(("figure", source.function_at(line), line, m.group(0)))
    return found


def gdscript(path, text, boundary, failing=frozenset()):
    """Every violation of the error convention in one GDScript file."""
    source = gdscript_source.Source(path, text)
    return (sentence_results(source, failing) + out_parameters(source) + error_states(source)
            + rewrites(source, boundary) + reports(source, boundary))


def comments_of(path, text):
    """(line, text) of every comment of a source file, by its language."""
    if path.endswith(".gd"):
        return [(n, t) for n, t, _ in gdscript_source.Source(path, text).comments]
    if path.endswith((".cpp", ".h", ".hpp", ".cc")):
        return _c_comments(text)
    return _hash_comments(text)


def _built_into_a_string(code, start, end):
    """Whether the .message at code[start:end] is an operand of + or %, or
    sits in a group that % formats."""
    left = _receiver_start(code, start)
    before = code[:left].rstrip()
    after = code[end:].lstrip()
    if before.endswith(("+", "%")) or after.startswith(("+", "%")):
        return True
    depth = 0
    for i in range(left - 1, -1, -1):
        ch = code[i]
        if ch in ")]}":
            depth += 1
        elif ch in "([{":
            if depth == 0:
                if code[:i].rstrip().endswith("%"):
                    return True
            else:
                depth -= 1
    return False


def _receiver_start(code, dot):
    """Where the expression before the '.' at dot begins (a name, a call, an index)."""
    i = dot
    while i > 0:
        ch = code[i - 1]
        if ch.isalnum() or ch in "_.":
            i -= 1
        elif ch in ")]":
            depth, j = 0, i - 1
            while j >= 0:
                if code[j] in ")]":
                    depth += 1
                elif code[j] in "([":
                    depth -= 1
                    if depth == 0:
                        break
                j -= 1
            i = max(j, 0)
        else:
            break
    return i


def _split_params(params):
    out, depth, current = [], 0, []
    for ch in params:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            out.append("".join(current).strip())
            current = []
        else:
            current.append(ch)
    if "".join(current).strip():
        out.append("".join(current).strip())
    return out


def _doc_blocks(comments):
    blocks, current, last = [], [], None
    for line, text, doc in comments:
        if doc and last is not None and line == last + 1:
            current.append((line, text))
        elif doc:
            if current:
                blocks.append(current)
            current = [(line, text)]
        else:
            if current:
                blocks.append(current)
            current = []
        last = line if doc else None
    if current:
        blocks.append(current)
    return blocks


def _hash_comments(text):
    """'#' comments of Python and shell: outside quotes on their line, at its
    start or after a space (shell's ${#list[@]} is code)."""
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        quote = None
        for i, ch in enumerate(line):
            if quote:
                if ch == quote and line[i - 1] != "\\":
                    quote = None
            elif ch in "\"'":
                quote = ch
            elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
                out.append((number, line[i + 1:]))
                break
    return out


def _c_comments(text):
    """// and /* */ comments of C++, outside string literals."""
    out, number, i, quote = [], 1, 0, None
    while i < len(text):
        ch = text[i]
        if ch == "\n":
            number += 1
        if quote:
            if ch == "\\":
                i += 2
                continue
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif text.startswith("//", i):
            end = text.find("\n", i)
            end = len(text) if end < 0 else end
            out.append((number, text[i + 2:end]))
            i = end
            continue
        elif text.startswith("/*", i):
            end = text.find("*/", i)
            end = len(text) if end < 0 else end
            for k, part in enumerate(text[i + 2:end].split("\n")):
                out.append((number + k, part))
            number += text[i:end].count("\n")
            i = end + 2
            continue
        i += 1
    return out
