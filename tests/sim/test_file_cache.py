"""Reading a data file once per process and file version (matsmi.sim.file_cache)."""

import os
from dataclasses import dataclass

import numpy as np
import pytest

from matsmi.sim.file_cache import file_version, per_file_version, read_only


def counting_reader():
    calls = []

    @per_file_version(maxsize=4)
    def read(path, scale=1.0):
        calls.append((str(path), scale))
        return {"values": np.loadtxt(path) * scale}

    return read, calls


def test_one_reading_per_file_version_and_options(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("1 2 3\n")
    read, calls = counting_reader()
    first = read(path)
    assert read(path) is first and read(str(path)) is first
    assert read(path, scale=2.0)["values"].tolist() == [2.0, 4.0, 6.0]
    assert len(calls) == 2  # one per options
    stat = path.stat()
    path.write_text("4 5 6\n")
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000))
    assert read(path)["values"].tolist() == [4.0, 5.0, 6.0]  # a file written anew: read anew
    assert len(calls) == 3


def test_what_is_kept_is_read_only(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("1 2 3\n")
    read, _ = counting_reader()
    with pytest.raises(ValueError, match="read-only"):
        read(path)["values"][0] = 9.0


def test_a_missing_file_goes_to_the_reader_uncached(tmp_path):
    read, calls = counting_reader()
    for _ in range(2):
        with pytest.raises(OSError):
            read(tmp_path / "missing.txt")
    assert len(calls) == 2
    assert file_version(tmp_path / "missing.txt") is None


def test_read_only_reaches_into_containers_and_dataclasses():
    @dataclass(frozen=True)
    class Pair:
        a: np.ndarray
        b: tuple

    value = Pair(np.zeros(2), (np.ones(1), [np.ones(1)], {"k": np.ones(1)}))
    read_only(value)
    arrays = [value.a, value.b[0], value.b[1][0], value.b[2]["k"]]
    assert not any(array.flags.writeable for array in arrays)
