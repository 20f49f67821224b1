# SPDX-License-Identifier: GPL-3.0-or-later
"""Readers for slurryFoam's files, shared by the study driver, the test
checkers and the plot scripts (standard library and numpy only).

A script finds this module by putting etc/python on sys.path, relative to
its own location, e.g. from tutorials/study:

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                    "..", "..", "etc", "python"))
    import slurryfoam

- read_entry(path, key): a dictionary entry as text ("contact/restitution"
  reaches into a subdictionary);
- read_scalar(path, key): the same as a number;
- read_dictionary(path): every top-level entry, as text;
- parse_list(text): an OpenFOAM list (N(...), List<T> N (...), N{value})
  as a numpy array;
- read_particles(path): a <time>/particles file (demCloudIO.C,
  seedParticles' particleFile.C) as a dict of arrays and numbers;
- read_dat(path): the columns of a function object's .dat file (the last
  '# time ...' header line names them), e.g. channelStats.dat,
  steadyState.dat, clog.dat;
- dat_path(case, name): postProcessing/<name>/<startTime>/<name>.dat.
"""

import os
import re

import numpy as np

__all__ = ["strip_comments", "dictionary_entries", "read_dictionary", "read_entry",
           "read_scalar", "parse_list", "read_particles", "read_dat", "dat_path"]

_COMMENT = re.compile(r'"(?:[^"\\\n]|\\.)*"|//[^\n]*|/\*.*?\*/', re.S)
_STRUCTURE = re.compile(r'"(?:[^"\\\n]|\\.)*"|[(){};]')
_KEYWORD = re.compile(r'\s*("(?:[^"\\\n]|\\.)*"|[^\s(){};"]+)')
_NO_DEFAULT = object()


def strip_comments(text):
    """text without // and /* */ comments (kept inside quoted strings)"""
    return _COMMENT.sub(lambda m: m.group(0) if m.group(0).startswith('"') else " ", text)


def _closing(text, start, opening):
    """index just past the ';' (or the '}' closing `opening`) that ends the
    entry value beginning at start"""
    depth = 0
    for m in _STRUCTURE.finditer(text, start):
        c = m.group(0)
        if c.startswith('"'):
            continue
        if c in "({":
            depth += 1
        elif c in ")}":
            depth -= 1
            if depth < 0:
                raise ValueError("unbalanced '%s' at offset %d" % (c, m.start()))
            if depth == 0 and opening == "{":
                return m.end()
        elif depth == 0 and opening != "{":
            return m.end()
    raise ValueError("entry starting at offset %d is not closed" % start)


def dictionary_entries(text):
    """(keyword, value text) of each top-level entry of a dictionary's text,
    in order; a subdictionary's value is the text between its braces.
    Directives (#include, #inputMode ...) are skipped."""
    text = strip_comments(text)
    i, n = 0, len(text)
    while i < n:
        m = _KEYWORD.match(text, i)
        if not m:
            if text[i:].strip():
                raise ValueError("cannot read an entry at offset %d: %r" % (i, text[i:i + 40]))
            return
        key = m.group(1)
        j = m.end()
        if key.startswith("#"):
            i = text.find("\n", j)
            i = n if i < 0 else i + 1
            continue
        k = j
        while k < n and text[k].isspace():
            k += 1
        if k < n and text[k] == "{":
            end = _closing(text, k, "{")
            yield key, text[k + 1:end - 1].strip()
        else:
            end = _closing(text, j, None)
            yield key, text[j:end - 1].strip()
        i = end


def _text(path_or_text):
    """the contents of a file, or the argument itself when it is dictionary
    text (it holds a ';' or a newline)"""
    if os.path.isfile(path_or_text):
        with open(path_or_text) as f:
            return f.read()
    if ";" in path_or_text or "\n" in path_or_text:
        return path_or_text
    raise FileNotFoundError(path_or_text)


def _name(path_or_text):
    return "text" if ";" in path_or_text or "\n" in path_or_text else path_or_text


def read_dictionary(path):
    """{keyword: value text} of the top-level entries of a dictionary file
    (a later entry of the same keyword replaces an earlier one, as in
    OpenFOAM)"""
    return dict(dictionary_entries(_text(path)))


def read_entry(path, key, default=_NO_DEFAULT):
    """The value text of entry key of a dictionary file (or text), e.g.
    read_entry("constant/demProperties", "contact/restitution") -> "0.9";
    "a/b" is entry b of subdictionary a. A missing entry returns default,
    or raises KeyError when no default is given."""
    text = _text(path)
    parts = key.split("/")
    for depth, part in enumerate(parts):
        entries = dict(dictionary_entries(text))
        if part not in entries:
            if default is not _NO_DEFAULT:
                return default
            where = "/".join(parts[:depth]) or "the top level"
            raise KeyError("%s: no entry %s at %s" % (_name(path), part, where))
        text = entries[part]
    return text


def read_scalar(path, key, default=_NO_DEFAULT):
    """read_entry as a float; of an entry with dimensions such as
    `nu [0 2 -1 0 0 0 0] 1e-06;` the last word"""
    value = read_entry(path, key, None)
    if value is None:
        if default is not _NO_DEFAULT:
            return default
        read_entry(path, key)  # raises the KeyError naming the entry
    return float(value.split()[-1])


def _convert(words, kind):
    if kind == "bool":
        truth = {"true": True, "on": True, "yes": True, "1": True,
                 "false": False, "off": False, "no": False, "0": False}
        return [truth[w] for w in words]
    if kind == "label":
        return [int(w) for w in words]
    return [float(w) for w in words]


_LIST = re.compile(r"^(?:List<(\w+)>\s*)?(?:(\d+)\s*)?([({])(.*)([)}])$", re.S)


def parse_list(text, kind=None):
    """An OpenFOAM list written in any of its ASCII forms, as a numpy array:
    `N(a b c)`, `List<T> N (a b c)`, `N{a}` (uniform), `(a b c)`; items that
    are tuples ((x y z) for vectors) give one row each. List<label> gives
    int, List<bool> bool, anything else float; kind ("label", "bool",
    "scalar") sets the type of a list written without List<T> (OpenFOAM
    writes short lists as N(...)). Raises ValueError when the text is not
    a list or its size disagrees with its items."""
    m = _LIST.match(text.strip())
    if not m or (m.group(3) == "(") != (m.group(5) == ")"):
        raise ValueError("not an OpenFOAM list: %r" % text[:60])
    size, bracket, body = m.group(2), m.group(3), m.group(4)
    kind = m.group(1) or kind
    if bracket == "{":
        if size is None:
            raise ValueError("a uniform list needs its size: %r" % text[:60])
        inner = body.strip()
        tuple_item = inner.startswith("(")
        item = _convert(inner.strip("()").split(), kind) if tuple_item else _convert([inner], kind)[0]
        rows = [item] * int(size)
    elif "(" in body:
        tuples = re.findall(r"\(([^()]*)\)", body)
        if re.sub(r"\(([^()]*)\)", " ", body).strip():
            raise ValueError("a list mixing tuples and single items: %r" % text[:60])
        rows = [_convert(t.split(), kind) for t in tuples]
        tuple_item = True
    else:
        rows = _convert(body.split(), kind)
        tuple_item = False
    if size is not None and len(rows) != int(size):
        raise ValueError("list says %s items, has %d" % (size, len(rows)))
    dtype = bool if kind == "bool" else int if kind == "label" else float
    if tuple_item and not rows:
        return np.zeros((0, 3), dtype=dtype)
    return np.array(rows, dtype=dtype)


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False, "on": True, "off": False}.get(text, text)


# Lists of the particles file that are not scalars
_PARTICLE_KINDS = {"id": "label", "waitingId": "label", "historyParticle": "label",
                   "historyPartner": "label", "historyIsWall": "bool"}


def read_particles(path):
    """A particles file as a dict: every list entry as a numpy array (id
    int, position/velocity/angularVelocity/force ... (N, 3) float, radius
    (N,) float, historyIsWall bool), a subdictionary as a dict (statistics:
    left, recycled, waiting), every other entry as a number (or text).
    Checks that id, position, velocity and radius hold nParticles items
    each."""
    out, unread = {}, {}
    for key, value in dictionary_entries(_text(path)):
        if key == "FoamFile":
            continue
        try:
            out[key] = parse_list(value, _PARTICLE_KINDS.get(key))
        except ValueError as e:
            unread[key] = e
            out[key] = _number(value)
            if isinstance(out[key], str) and ";" in out[key]:
                # a subdictionary (statistics: left, recycled, waiting)
                out[key] = {k: _number(v) for k, v in dictionary_entries(value)}
    n = out.get("nParticles")
    for key in ("id", "position", "velocity", "radius"):
        if key not in out or not isinstance(out[key], np.ndarray):
            raise ValueError("%s: %s" % (_name(path), "entry %s: %s" % (key, unread[key])
                                         if key in unread else "no list entry " + key))
        if isinstance(n, int) and len(out[key]) != n:
            raise ValueError("%s: %s has %d items, nParticles %d" % (_name(path), key, len(out[key]), n))
    return out


def read_dat(path):
    """Columns of a function object's .dat file as {name: numpy array}, in
    the file's order. The names come from the last '#' line whose first word
    is 'time'. An incomplete last line (a run still writing) is left out;
    any other line that does not hold one number per column raises
    ValueError."""
    names, rows, bad = None, [], None
    with open(path) as f:
        lines = f.read().split("\n")
    last = max((i for i, l in enumerate(lines) if l.strip()), default=-1)
    for i, line in enumerate(lines):
        if line.startswith("#"):
            words = line[1:].split()
            if words and words[0] == "time":
                names = words
            continue
        if not line.strip():
            continue
        try:
            row = [float(w) for w in line.split()]
        except ValueError:
            row = None
        if names is None or row is None or len(row) != len(names):
            if i == last and names is not None:
                continue
            bad = bad or "%s:%d: %r does not match the header %s" % (path, i + 1, line[:60], names)
            continue
        rows.append(row)
    if names is None:
        raise ValueError("%s: no '# time ...' header line" % path)
    if bad:
        raise ValueError(bad)
    table = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return {name: table[:, k] for k, name in enumerate(names)}


def dat_path(case, name="channelStats", start=None):
    """postProcessing/<name>/<start>/<name>.dat of a case; without start, the
    latest start time that has the file (None if there is none)"""
    base = os.path.join(case, "postProcessing", name)
    if start is not None:
        return os.path.join(base, str(start), name + ".dat")
    starts = []
    for d in os.listdir(base) if os.path.isdir(base) else []:
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(base, d, name + ".dat")):
            starts.append((t, d))
    return os.path.join(base, max(starts)[1], name + ".dat") if starts else None
