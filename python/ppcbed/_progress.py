"""Progress of a long sweep or league: a callable of yours, or a text bar on stderr that works
in a terminal and in a notebook."""
import sys
import time


class TextBar:
    """`done/total runs [#####.....] 12 s`, redrawn in place on stderr; a line of its own at the end."""

    def __init__(self, stream=None, width=30):
        self.stream = stream or sys.stderr
        self.width = width
        self.start = time.monotonic()
        self.drawn = False

    def __call__(self, event, text, a, b):
        if event == "progress":
            done, total = a, b
            filled = int(self.width * done / total) if total else self.width
            self.stream.write("\r%d/%d %s [%s%s] %.0f s" % (done, total, text, "#" * filled, "." * (self.width - filled),
                                                            time.monotonic() - self.start))
            self.stream.flush()
            self.drawn = True
        elif event == "end" and self.drawn:
            self.stream.write("\n")
            self.stream.flush()
            self.drawn = False
        elif event == "notice":
            self.stream.write(("\n" if self.drawn else "") + "ppcbed: " + text + "\n")
            self.drawn = False


def callback(progress):
    """The callable a study reports to: progress=True → a TextBar, False/None → none, or yours,
    called as progress(done, total, unit) (notices are printed)."""
    if progress is True:
        return TextBar()
    if not progress:
        return None
    if not callable(progress):
        raise TypeError("progress must be True, False or a callable progress(done, total, unit)")

    def forward(event, text, a, b):
        if event == "progress":
            progress(a, b, text)
        elif event == "notice":
            sys.stderr.write("ppcbed: " + text + "\n")

    return forward
