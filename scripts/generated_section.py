"""Replaces the generated part of a document: the text between a begin and an end marker."""
import sys


def replace_between(path, begin, end, text):
    """Puts `text` between the markers `begin` and `end` of the file at `path`; exits naming the file without them."""
    with open(path) as f:
        doc = f.read()
    if begin not in doc or end not in doc:
        sys.exit(f"{path}: no '{begin}' ... '{end}' markers")
    a = doc.index(begin) + len(begin)
    b = doc.index(end)
    with open(path, "w") as f:
        f.write(doc[:a] + "\n" + text + "\n" + doc[b:])


def publish(path, begin, end, text):
    """Prints `text` when `path` is None, else puts it between the markers of that file (replace_between)."""
    if path is None:
        print(text)
    else:
        replace_between(path, begin, end, text)
