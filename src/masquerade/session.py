"""Compose a runtime from what the command line is given: names and specs become objects.

A persona is a preset name or a behaviour database file; a pose source is a spec (`sim:cafe`,
`replay:FILE`, `camera:0`, ...) or a `PoseSource` already built (evaluation hands a `SimSource`
of a generated scenario); a driver is a spec (`sim`, `record:FILE`, `stream:ws://…`, `ros2`).
`Runtime` itself only takes objects.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from masquerade.actions.library import ActionLibrary, load_library
from masquerade.drivers.registry import open_driver
from masquerade.events import EventBus, WarningEvent
from masquerade.perception.sources import PoseSource, open_source, pose_options
from masquerade.persona.presets import load_persona
from masquerade.runtime import Clock, Runtime, RuntimeConfig
from masquerade.vocabulary import Vocabulary, default_vocabulary


def open_runtime(
    persona: str,
    source: str | PoseSource,
    driver: str = "sim",
    *,
    seed: int = 0,
    clock: Clock | None = None,
    config: RuntimeConfig | None = None,
    vocabulary: Vocabulary | None = None,
    robot: str = "default",
    personas: Sequence[str] = (),
    bus: EventBus | None = None,
    library: ActionLibrary | None = None,
    source_name: str | None = None,
    pose_model: Path | None = None,
    max_people: int | None = None,
    assume_rest: bool = False,
) -> Runtime:
    """The runtime of one session.

    `personas` are further presets the viewer may switch to. The seed drives everything random:
    the scenario's noise (of a source opened here) and the engine's stochastic rows. Pass a loaded
    `library` to run many sessions without checking the robot's motion variants again each time.
    `source_name` labels a source given as an object in the log (default: its spec or class).
    A real robot starts from where its driver measures it, unless `assume_rest` (see `open_driver`).
    """
    vocab = vocabulary or default_vocabulary()
    database = load_persona(persona, vocab)
    choices = {database.persona.name: database}
    for name in personas:
        other = load_persona(name, vocab)
        choices.setdefault(other.persona.name, other)
    library = library or load_library(robot, motion_names=vocab.motion_names)
    bus = bus or EventBus()
    robot_driver = open_driver(
        driver,
        library.robot.joints,
        on_violation=lambda violation: bus.publish(WarningEvent(violation.t, str(violation))),
        rest=library.robot.rest_pose.tolist(),
        robot=library.robot.config,
        assume_rest=assume_rest,
    )
    if isinstance(source, str):
        source_name = source_name or source
        camera = library.robot.config.camera  # where the camera sits, and its field of view if known
        source = open_source(
            source,
            rng=np.random.default_rng(seed),
            camera=camera.pose(),
            horizontal_fov=None if camera.horizontal_fov is None else math.radians(camera.horizontal_fov),
            **pose_options(pose_model, max_people),
        )
    return Runtime(
        source=source,
        source_name=source_name or type(source).__name__,
        database=database,
        vocabulary=vocab,
        library=library,
        driver=robot_driver,
        bus=bus,
        clock=clock,
        config=replace(config or RuntimeConfig(), seed=seed),
        personas=choices,
    )
