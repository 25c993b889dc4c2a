"""The studio's garbage-collection guard: cycles are collected on the GUI thread only, while a window lives."""

from __future__ import annotations

import gc
import threading
import weakref

from PySide6.QtCore import QCoreApplication, QEvent, QObject

from app.main_thread_gc import MainThreadCollector


class _Node:
    pass


def test_cycles_are_collected_on_the_gui_thread_only(qapp, qtbot):
    owner = QObject()
    collector = MainThreadCollector(owner, interval_ms=20)
    threads: list[threading.Thread] = []

    def note(phase: str, _info: dict) -> None:
        if phase == "start":
            threads.append(threading.current_thread())

    gc.callbacks.append(note)
    try:
        assert not gc.isenabled()

        def churn() -> None:  # far past the first generation's threshold, on a background thread
            for _ in range(50_000):
                cycle: list = []
                cycle.append(cycle)

        worker = threading.Thread(target=churn)
        worker.start()
        worker.join()
        node = _Node()
        node.me = node
        ref = weakref.ref(node)
        del node
        qtbot.waitUntil(lambda: ref() is None, timeout=60000)  # the GUI thread's timer collected the cycle
    finally:
        gc.callbacks.remove(note)
        collector.stop()
    assert threads and all(t is threading.main_thread() for t in threads)


def test_automatic_collection_returns_when_the_last_collector_stops(qapp):
    before = gc.isenabled()
    owners = QObject(), QObject()
    first, second = MainThreadCollector(owners[0]), MainThreadCollector(owners[1])
    first.stop()
    assert not gc.isenabled()  # the second still holds it
    second.stop()
    assert gc.isenabled() == before
    second.stop()  # stopping twice changes nothing
    assert gc.isenabled() == before


def test_a_destroyed_owner_releases_its_collector_once(qapp):
    before = gc.isenabled()
    owner, other_owner = QObject(), QObject()
    collector = MainThreadCollector(owner)
    other = MainThreadCollector(other_owner)
    owner.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    collector.stop()  # released already with its owner: this must not release the other window's hold
    assert not gc.isenabled()
    other.stop()
    assert gc.isenabled() == before
