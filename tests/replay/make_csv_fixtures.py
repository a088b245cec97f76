#!/usr/bin/python3
"""Writes tests/replay/fixtures/: observation files as numpy's savetxt and pandas' to_csv write
them, for flipnet-replay's reader (tests/replay/test_observation_csv_reads_numpy_and_pandas.cc,
tests/replay/replay_formats.cmake; the formats are docs/replay.md).

Run by hand, never in the build:  /usr/bin/python3 tests/replay/make_csv_fixtures.py
Needs numpy and Debian's python3-pandas (apt-get install -y python3-pandas), only for this.

Every file holds the first 40 rows of models/double-integrator/flipnet-observations.csv
(float32 values, so each format below reads back to the same float32 observations), or two
episodes of 20 rows each. The tests compare what is read with that file's own rows, and the
actions with a replay of that file.
"""
import pathlib

import numpy as np
import pandas as pd

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "models" / "double-integrator" / "flipnet-observations.csv"
OUT = ROOT / "tests" / "tools" / "fixtures"
ROWS = 40
NAMES = ["position_m", "velocity_m_per_s"]


def main():
    obs = np.loadtxt(SOURCE, delimiter=",", dtype=np.float32)[:ROWS].astype(np.float64)
    episodes = [obs[: ROWS // 2], obs[ROWS // 2 :]]
    frame = pd.DataFrame(obs, columns=NAMES)
    OUT.mkdir(exist_ok=True)

    # numpy: the defaults (space, %.18e), a comma, a '# '-prefixed header, tab + CRLF + %.9g.
    np.savetxt(OUT / "numpy_default.txt", obs)
    np.savetxt(OUT / "numpy_comma.csv", obs, delimiter=",")
    np.savetxt(OUT / "numpy_comma_header.csv", obs, delimiter=",", header=",".join(NAMES))
    np.savetxt(OUT / "numpy_tab_crlf.tsv", obs, delimiter="\t", fmt="%.9g", newline="\r\n")
    # Episodes: each savetxt call's header is the reset marker line "# reset".
    with open(OUT / "numpy_episodes.csv", "w") as f:
        for episode in episodes:
            np.savetxt(f, episode, delimiter=",", header="reset")

    # pandas: the default (header, unnamed index), index=False, a named index, unnamed columns
    # (names 0, 1) with and without the index, space-separated, and NaN (an empty field).
    frame.to_csv(OUT / "pandas_index.csv")
    frame.to_csv(OUT / "pandas_no_index.csv", index=False)
    frame.rename_axis("step").to_csv(OUT / "pandas_named_index.csv")
    pd.DataFrame(obs).to_csv(OUT / "pandas_default_names.csv")
    pd.DataFrame(obs).to_csv(OUT / "pandas_default_names_no_index.csv", index=False)
    frame.to_csv(OUT / "pandas_space_index.txt", sep=" ")
    with_nan = frame.copy()
    with_nan.iloc[3, 1] = np.nan
    with_nan.to_csv(OUT / "pandas_nan.csv")
    # Episodes: to_csv once per episode into one file, the marker line between them.
    with open(OUT / "pandas_episodes.csv", "w") as f:
        for i, episode in enumerate(episodes):
            if i > 0:
                f.write("# reset\n")
            pd.DataFrame(episode, columns=NAMES).to_csv(f)


if __name__ == "__main__":
    main()
