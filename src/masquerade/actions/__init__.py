"""Action library: states → joint trajectories and faces, smooth transitions within limits.

- `robot`: `load_robot(name_or_path)` → `RobotModel` (URDF via yourdfpy + a `masquerade.robot/1`
  config; forward kinematics and self-collision via pinocchio/coal).
- `clips`: `Clip` (keyframes → C² quintic trajectory, slowed where it would break a limit),
  `load_clips`, `masquerade.clip/1` files in `data/motions/<robot>/`.
- `retarget`: BVH motion capture → a clip (`masquerade actions retarget`).
- `library`: `load_library()` → `ActionLibrary` (13 clips × 7 waist-yaw variants, checked and
  repaired; `nearest_variant(heading)`).
- `transitions`: `TransitionPlanner.plan(start, target)` → `Transition` (one ruckig solve);
  `RoutePlanner.plan` → `Route` (the direct transition, or a detour where it touches the body).
- `player`: `ActionPlayer(library, control_rate)`: `play`, `rest`, `step` → `JointCommand`.
- `stage`: `Actions.apply(t, decision)`: the yaw variant, the restart rule and the face change.
- `check`: `check_library` (every variant and transition), `export_rows`.

Heavy libraries (ruckig, yourdfpy, pinocchio) are the `robot` extra, imported on first use.
"""
