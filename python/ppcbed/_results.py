"""What ppcbed's calls return: a run's trace and summary, a sweep's rows, a league's tables."""
import csv
import json
from collections.abc import Mapping

import numpy as np


class Trace(Mapping):
    """A run's trace: one float64 array of rows × columns (`values`); trace["e"] is a view of its
    column, not a copy. Columns are declared once by name, unit and role (t, x1…xn, yd, e, v, u,
    then the controller's signals)."""

    def __init__(self, columns, values):
        self.names = [c[0] for c in columns]
        self.units = {c[0]: c[1] for c in columns}
        self.roles = {c[0]: c[2] for c in columns}
        self.values = values
        self._index = {name: i for i, name in enumerate(self.names)}

    def __getitem__(self, name):
        try:
            return self.values[:, self._index[name]]
        except KeyError:
            raise KeyError("the trace has no column %r; it has %s" % (name, ", ".join(self.names))) from None

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    @property
    def rows(self):
        return self.values.shape[0]

    def role(self, role):
        """The column with `role` ("funnel", "decay_rate", …), or None."""
        for name in self.names:
            if self.roles[name] == role:
                return self[name]
        return None

    def to_pandas(self):
        import pandas as pd
        return pd.DataFrame(self.values, columns=self.names, copy=False)

    def __repr__(self):
        return "Trace(%d rows: %s)" % (self.rows, ", ".join(self.names))


class RunResult:
    """One run: `summary` (summary.json as a dict), `trace` (a Trace), `resolved_yaml` (the
    scenario with every default filled in), `files` (the folder's files, when run into one)."""

    def __init__(self, summary, trace, resolved_yaml, files):
        self.summary = summary
        self.trace = trace
        self.resolved_yaml = resolved_yaml
        self.files = files

    @property
    def status(self):
        return self.summary["status"]

    def to_pandas(self):
        return self.trace.to_pandas()

    def __repr__(self):
        return "RunResult(%s, %s, t = %s s)" % (self.summary["controller"]["name"] if isinstance(
            self.summary.get("controller"), dict) else self.summary.get("controller"), self.status,
            self.summary.get("end_time"))


def _column(values):
    """Numbers as a float64 array (an empty field is NaN), anything else as str."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values])
    except ValueError:
        return np.array(values, dtype=object)


def read_sweep_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: _column([r[i] for r in body]) for i, name in enumerate(header)}


class SweepResult:
    """A sweep: `rows` (sweep.csv as columns: index, controller, the grid keys, the metrics),
    `outcome` (what the library returned: complete, written, counts, threads, wall_s),
    `heat_maps`, `csv_path`, `report` (report.html when complete and unsharded)."""

    def __init__(self, outcome):
        self.outcome = outcome
        self.complete = outcome["complete"]
        self.csv_path = outcome["csv_path"]
        self.heat_maps = outcome["heat_maps"]
        self.report = outcome["report"] or None
        self.rows = read_sweep_csv(self.csv_path)

    def to_pandas(self):
        import pandas as pd
        return pd.read_csv(self.csv_path, keep_default_na=False, na_values=[""])

    def __repr__(self):
        return "SweepResult(%d rows, %s)" % (len(self.rows.get("index", [])),
                                            "complete" if self.complete else "interrupted")


class LeagueResult:
    """A league: `markdown` (league.md), `table` (league.json as a dict), the paths, and
    `complete` / `sharded` as the library returned them."""

    def __init__(self, outcome):
        self.outcome = outcome
        self.complete = outcome["complete"]
        self.sharded = outcome["sharded"]
        self.markdown = outcome["markdown"]
        self.md_path = outcome["md_path"] or None
        self.json_path = outcome["json_path"] or None
        self.report = outcome["report"] or None
        self.table = None
        if self.json_path:
            with open(self.json_path) as f:
                self.table = json.load(f)

    def __repr__(self):
        return "LeagueResult(%s)" % ("complete" if self.complete else "interrupted")
