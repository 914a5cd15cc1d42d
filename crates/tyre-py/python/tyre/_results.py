"""Results that are dicts of NumPy arrays, with ``to_pandas()``."""

import numpy as np


class _Columns(dict):
    """A dict of equally shaped NumPy arrays (one per quantity)."""

    def to_pandas(self):
        """The columns as a ``pandas.DataFrame`` (one row per point; arrays of more than one
        dimension are flattened in C order). Needs pandas."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("to_pandas() needs pandas: pip install pandas") from None
        return pd.DataFrame({k: np.ravel(v) for k, v in self.items()})


class SweepResult(_Columns):
    """The steady states of ``Tyre.sweep``: a dict of arrays of the broadcast shape of the
    inputs. Keys: the inputs (``load``, ``slip_angle_deg``, ``longitudinal_force``, ``speed``,
    and ``path_radius``, ``lateral_force`` when given) and the scalar keys of
    ``tyre steady --json`` (``alpha1``, ``alpha2``, ``d1``, ``d2``, ``d3``, ``delta``,
    ``delta1``, ``spin_ratio``, ``F1``, ``F2``, ``P``, ``M2``, ``M3``, ``contact_length_m``,
    ``contact_centre_shift_m``, ``deflection_m``), all float64 (NaN where a point failed or a
    key does not apply), and ``error``: an object array, the reason of each failed point or
    ``None``."""

    @property
    def failed(self):
        """Boolean array: where the point failed."""
        return np.vectorize(lambda e: e is not None, otypes=[bool])(self["error"])


class CharacteristicsResult(_Columns):
    """The rows of ``Tyre.characteristics``: one array per key of the rows of
    ``tyre characteristics --json`` (``load_n``, ``cornering_stiffness_n_per_rad``, …,
    ``within_validity``, ``warnings``) and ``error`` (the reason of a failed load, else
    ``None``; its values are NaN). ``document`` is the whole JSON object of the command."""

    document: dict

    @classmethod
    def from_json(cls, document):
        rows = document["rows"]
        keys = []
        for row in rows:
            for k in row:
                if k not in keys and k != "error":
                    keys.append(k)
        columns = {}
        for k in keys:
            values = [row.get(k) for row in rows]
            if k == "within_validity":
                columns[k] = np.array([bool(v) for v in values], dtype=bool)
            elif k == "warnings":
                columns[k] = np.array(
                    [v if v is not None else [] for v in values] + [None], dtype=object
                )[:-1]
            else:
                columns[k] = np.array(
                    [np.nan if v is None else v for v in values], dtype=np.float64
                )
        columns["error"] = np.array([row.get("error") for row in rows] + [None], dtype=object)[:-1]
        result = cls(columns)
        result.document = document
        return result
