"""How many of the ways the player takes come within a robot's collision margin between the 10 Hz
samples they are checked at: `python tools/ways_between_samples.py ROBOT [COUNT]`.

COUNT transitions of `actions check` (each whole second of a clip into the start of another, drawn
with seed 1) are planned as the player plans them; each way found clear is sampled again at 100 Hz.
"""

import json
import random
import sys

import numpy as np

from masquerade.actions.library import load_library
from masquerade.actions.transitions import Playing, RoutePlanner


def main(robot: str, count: int) -> None:
    library = load_library(robot)
    planner = RoutePlanner(library.robot)
    names = library.motion_names
    cases = [
        (index, source, second, target)
        for index in range(len(library.yaw_offsets))
        for source in names
        for second in range(int(library.clip(source, index).duration) + 1)
        for target in names
        if target != source
    ]
    random.Random(1).shuffle(cases)
    clear, within, nearest, fastest = 0, 0, [], 0.0
    for index, source, second, target in cases[:count]:
        clip = library.clip(source, index)
        way = planner.plan(
            clip.state(second), library.clip(target, index).state(0.0), (Playing(clip), second)
        )
        if way.touching is not None or way.duration <= 0.01:
            continue
        clear += 1
        states = [way.state(t) for t in np.arange(0.0, way.duration, 0.01)]
        fastest = max(fastest, max(float(np.abs(velocity).max()) for _, velocity, _ in states))
        distances = [d for position, _, _ in states for _, _, d in library.robot.collisions(position)]
        if distances:
            within += 1
            nearest.append(min(distances))
    print(
        json.dumps(
            {
                "robot": robot,
                "ways_clear": clear,
                "within_the_margin_at_100_hz": within,
                "nearest_mm": round(min(nearest) * 1e3, 1) if nearest else None,
                "fastest_joint_rad_s": round(fastest, 2),
            }
        )
    )


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 400)
