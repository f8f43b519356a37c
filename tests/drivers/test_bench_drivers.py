"""Cost of the driver boundary per control tick (100 Hz leaves 10 ms for everything)."""

from __future__ import annotations

import math
from pathlib import Path

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.actions.face_svg import face_svg
from masquerade.drivers import LimitGuard, open_driver

JOINTS = tuple(JointSpec(f"joint_{i}", -2.0, 2.0, 3.0, 10.0, 100.0) for i in range(16))
NAMES = tuple(spec.name for spec in JOINTS)


def commands(n: int) -> list[JointCommand]:
    return [
        JointCommand(
            0.01 * k,
            NAMES,
            tuple(math.sin(0.01 * k + i) for i in range(16)),
            tuple(math.cos(0.01 * k + i) for i in range(16)),
            tuple(-math.sin(0.01 * k + i) for i in range(16)),
        )
        for k in range(n)
    ]


def test_bench_limit_check_16_joints(benchmark) -> None:  # type: ignore[no-untyped-def]
    stream = commands(1000)

    def check_all() -> int:
        guard = LimitGuard(JOINTS, start=stream[0].positions)
        return sum(guard.check(c) is not None for c in stream)

    assert benchmark(check_all) == 1000


def test_bench_stream_send_16_joints(benchmark) -> None:  # type: ignore[no-untyped-def]
    stream = commands(1000)
    with open_driver("stream:ws://127.0.0.1:0", JOINTS) as driver:
        index = iter(range(10**9))

        def send_one() -> None:
            k = next(index)
            c = stream[k % 1000]
            driver.send(JointCommand(0.01 * k, c.names, c.positions, (), ()))

        benchmark(send_one)


def test_bench_record_send_16_joints(benchmark, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    stream = commands(1000)
    with open_driver(f"record:{tmp_path / 'bench.jsonl'}", JOINTS) as driver:
        index = iter(range(10**9))

        def send_one() -> None:
            k = next(index)
            c = stream[k % 1000]
            driver.send(JointCommand(0.01 * k, c.names, c.positions, (), ()))

        benchmark(send_one)


def test_bench_blended_face_svg(benchmark) -> None:  # type: ignore[no-untyped-def]
    assert benchmark(face_svg, "excited", "cry", 0.4).startswith("<svg")
