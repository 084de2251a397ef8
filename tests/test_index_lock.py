"""The index's read-write lock: shared reads, exclusive writes, and writers that get in."""

from __future__ import annotations

import threading
import time

from service.index import ReadWriteLock


def test_a_writer_gets_in_while_reads_overlap_without_pause() -> None:
    lock = ReadWriteLock()
    stop = threading.Event()

    def read() -> None:
        while not stop.is_set():
            with lock.reading():
                time.sleep(0.005)  # each reader's hold overlaps the next one's

    readers = [threading.Thread(target=read) for _ in range(3)]
    for reader in readers:
        reader.start()
        time.sleep(0.002)
    started = time.perf_counter()
    got = threading.Event()

    def write() -> None:
        with lock.writing():
            got.set()

    writer = threading.Thread(target=write)
    writer.start()
    try:
        assert got.wait(5.0), "the writer never got the lock"
        assert time.perf_counter() - started < 1.0
    finally:
        stop.set()
        writer.join()
        for reader in readers:
            reader.join()


def test_reads_share_and_a_write_excludes_them() -> None:
    lock = ReadWriteLock()
    second_read = threading.Event()
    read_after_write = threading.Event()

    def read(done: threading.Event) -> None:
        with lock.reading():
            done.set()

    with lock.reading():
        reader = threading.Thread(target=read, args=(second_read,))
        reader.start()
        assert second_read.wait(2.0)  # a second reader gets in beside the first
        reader.join()
    with lock.writing():
        reader = threading.Thread(target=read, args=(read_after_write,))
        reader.start()
        assert not read_after_write.wait(0.2)  # no reader while the writer holds it
    assert read_after_write.wait(2.0)
    reader.join()
