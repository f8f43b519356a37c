import os
from pathlib import Path

import pytest

from masquerade.io import (
    InputError,
    atomic_write_bytes,
    atomic_write_text,
    check_writable,
    open_output,
    write_line,
)


def test_atomic_write_replaces_whole_file_and_leaves_no_temporary(tmp_path: Path):
    target = tmp_path / "sub" / "out.json"
    atomic_write_text(target, "first")
    atomic_write_text(target, "second")
    assert target.read_text() == "second"
    assert os.listdir(target.parent) == ["out.json"]
    assert target.stat().st_mode & 0o777 == 0o644


def test_failed_write_keeps_the_old_file(tmp_path: Path):
    target = tmp_path / "out.json"
    atomic_write_text(target, "old")

    with pytest.raises(TypeError):
        atomic_write_bytes(target, "not bytes")  # type: ignore[arg-type]  # fails inside the write
    assert target.read_text() == "old"
    assert os.listdir(tmp_path) == ["out.json"]


def test_a_symlink_is_followed_never_replaced(tmp_path: Path):
    target = tmp_path / "real.json"
    target.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(target)
    atomic_write_text(link, "new")
    assert link.is_symlink() and target.read_text() == "new"


def test_a_special_file_is_written_in_place_never_replaced(tmp_path: Path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        atomic_write_text(fifo, "through the pipe")
        assert os.read(reader, 100) == b"through the pipe"
    finally:
        os.close(reader)
    assert fifo.is_fifo()


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_full_disk_is_one_clear_error_and_the_device_stays():
    with pytest.raises(InputError, match="/dev/full: cannot write: No space left"):
        atomic_write_text(Path("/dev/full"), "x" * 10000)
    assert Path("/dev/full").is_char_device()


def test_unwritable_outputs_are_refused_before_the_work(tmp_path: Path):
    with pytest.raises(InputError, match="is a folder"):
        check_writable(tmp_path)
    with pytest.raises(InputError, match=r"/proc/.*cannot write"):
        check_writable(Path("/proc/masquerade-out.json"))
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(InputError, match="cannot write"):
        check_writable(blocker / "out.json")  # a file where the folder should be
    with pytest.raises(InputError, match="is a folder"):
        open_output(tmp_path)


def test_a_streamed_output_keeps_each_line_as_it_is_written(tmp_path: Path):
    path = tmp_path / "log.jsonl"
    file = open_output(path)
    write_line(file, "one")
    assert path.read_text() == "one\n", "on disk before close: a killed process keeps it"
    file.close()
