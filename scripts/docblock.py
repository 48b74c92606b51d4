"""Generated blocks in the docs: the text between a begin and an end marker is replaced by a
script's output, written through a temporary file and a rename (never a half-written page)."""
import os


def replace_block(path, begin, end, body):
    """Puts `body` between the `begin` and `end` markers of the file at `path` (both kept)."""
    text = open(path, encoding="utf-8").read()
    i, j = text.find(begin), text.find(end)
    if i < 0 or j < i:
        raise SystemExit("%s: no '%s' ... '%s' markers" % (path, begin, end))
    text = text[:i + len(begin)] + "\n" + body + "\n" + text[j:]
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
