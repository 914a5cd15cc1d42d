"""Progress bars for long computations: tqdm when it is installed (an optional dependency)."""


def bar(total, desc, enabled, long):
    """A tqdm bar of ``total`` units, or ``None``.

    ``enabled`` is ``True`` (a bar; tqdm must be installed), ``False`` (none) or ``None``
    (a bar when tqdm is installed and the work is ``long``).
    """
    if enabled is False or (enabled is None and not long):
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        if enabled:
            raise ImportError("progress=True needs tqdm: pip install tqdm") from None
        return None
    return tqdm(total=total, desc=desc, leave=False)
