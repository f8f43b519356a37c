"""Perception engine: body poses of the people in front of the robot → observations and curiosity.

- `skeleton`: `Skeleton` (named keypoints, REP-103, metres) and `Frame`, the one body type.
- `formats`: converters into it: `bvh` (reader and placement), `zed`, `mediapipe`, `coco`, `jsonl`.
- `sources`: `PoseSource` and `open_source("sim:cafe" | "replay:FILE" | "camera:0" | ...)`.
- `features` → `Observation` factors, `curiosity` → Φ of equation (5), `tracking` → the guest base.
- `engine.Perception`: one frame in, `Guest`s out; `config.PerceptionConfig` holds every threshold.
"""
