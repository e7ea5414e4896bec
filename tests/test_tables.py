"""Result tables on the real file system: atomic writes and the part-file snapshot table."""

from __future__ import annotations

import numpy as np
import pandas as pd

from spore_kit.runtime.tables import PartedTable, at_times, write_table


def _block(t: float, n: int = 4) -> pd.DataFrame:
    return pd.DataFrame({"t_s": t, "pre": np.arange(n), "theta": np.linspace(0, 1, n)})


def test_parts_read_as_one_table_in_index_order(tmp_path):
    table = PartedTable(tmp_path / "synapses.parquet")
    table.keep(below=0)
    blocks = [_block(t) for t in (0.0, 250.0, 500.0, 750.0, 1000.0, 1250.0, 1500.0, 1750.0, 2000.0, 2250.0, 2500.0)]
    for i, b in enumerate(blocks):  # index 10 sorts after 9 only if zero-padded
        table.append(b, i)
    (table.path / ".part-00000011.parquet.tmp").write_bytes(b"half a file")  # a write cut short
    whole = pd.concat(blocks, ignore_index=True)
    pd.testing.assert_frame_equal(pd.read_parquet(table.path), whole)
    write_table(whole, tmp_path / "whole.parquet")  # the layout before part files
    pd.testing.assert_frame_equal(pd.read_parquet(table.path), pd.read_parquet(tmp_path / "whole.parquet"))


def test_keep_drops_later_parts_and_an_old_whole_file(tmp_path):
    path = tmp_path / "synapses.parquet"
    write_table(_block(0.0), path)  # an earlier run's single-file table in the same place
    table = PartedTable(path)
    table.keep(below=0)
    assert path.is_dir() and not any(path.iterdir())
    for i in range(4):
        table.append(_block(float(i)), i)
    (path / ".part-00000002.parquet.k1ll3d.tmp").write_bytes(b"half a file")  # a kill mid-write
    table.keep(below=2)  # a resumed run had saved parts 0 and 1
    assert sorted(pd.read_parquet(path).t_s.unique()) == [0.0, 1.0]
    assert sorted(p.name for p in path.iterdir()) == ["part-00000000.parquet", "part-00000001.parquet"]


def test_reading_chosen_times_keeps_a_part_that_holds_only_t_zero(tmp_path):
    """pyarrow's "in" filter drops the t = 0 part (its statistics: min = max = 0); `at_times` does not."""
    table = PartedTable(tmp_path / "synapses.parquet")
    table.keep(below=0)
    for index, t in enumerate((0.0, 250.0, 500.0)):
        table.append(pd.DataFrame({"t_s": [t, t], "pre": [0, 1], "theta": [0.5, -0.5]}), index)
    chosen = pd.read_parquet(table.path, filters=at_times([0.0, 500.0]))
    assert sorted(chosen.t_s) == [0.0, 0.0, 500.0, 500.0]
    one = pd.read_parquet(table.path, filters=at_times([0.0], ("pre", "==", 1)))
    assert list(one.theta) == [-0.5]
