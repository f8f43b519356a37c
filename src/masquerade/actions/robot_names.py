"""Robots by short name: the project's own, and example-robot-data's and qibullet's when installed.

The project's robots are the configs under `data/robots`. example-robot-data (the pinocchio team's
package of real URDFs with meshes, laid out as ROS packages under `share/example-robot-data/robots`)
gives one name per description folder: the folder's name without `_description` or `_data`
(`tiago_description` → `tiago`). Its URDF is the folder's only one, else the one named after the
robot, else the one `CHOSEN_URDFS` names; a folder with several URDFs and no choice gets no name.
A name resolves by running `init-robot` on that URDF into the user cache, once per URDF, masquerade
version and init-robot code (the file name carries their digest), so what `--robot tiago` plays is exactly
what `masquerade actions init-robot tiago.urdf` writes. qibullet (SoftBank's simulator) ships the
URDFs of NAO and Pepper (`nao`, `pepper`; its Romeo yields to example-robot-data's); their meshes come
only with SoftBank's licence, through qibullet's own installer, and until then their shapes are
approximated.
"""

from __future__ import annotations

import hashlib
import importlib.util
import warnings
from dataclasses import dataclass
from importlib import metadata, resources
from pathlib import Path

from masquerade import __version__
from masquerade.io import InputError, atomic_write_text

EXAMPLE_ROBOT_DATA = "example-robot-data"
QIBULLET = "qibullet"
FOLDER_SUFFIXES = ("_description", "_data")
# Folders holding several URDFs, none named after the robot: the one a persona is played on.
CHOSEN_URDFS = {
    "talos": "talos_full_v2",  # the whole robot with its meshes (the others: one arm, reduced, boxes)
    "g1": "g1_29dof_rev_1_0",  # the body; the variant with hands adds 14 finger joints that never move
}


@dataclass(frozen=True)
class NamedRobot:
    """A robot `--robot NAME` accepts: a config of the project's, or a URDF configured on first use."""

    name: str
    origin: str  # "masquerade" or the package the URDF comes from
    path: Path  # the config (the project's) or the URDF (configured into the cache)

    @property
    def cached_config(self) -> Path:
        """Where init-robot's config for this URDF (its place too: the config names it, and a
        reinstall elsewhere leaves the old place empty), masquerade version and init-robot code goes
        (the code too: a development checkout keeps its version while its guesses improve)."""
        import platformdirs

        guesser = resources.files("masquerade.actions").joinpath("init_robot.py").read_bytes()
        place = str(self.path.resolve()).encode()
        digest = hashlib.sha256(b"\0".join((__version__.encode(), guesser, place, self.path.read_bytes())))
        return (
            platformdirs.user_cache_path("masquerade")
            / "robots"
            / f"{self.name}-{digest.hexdigest()[:16]}.yaml"
        )

    @property
    def configured(self) -> bool:
        return self.origin == "masquerade" or self.cached_config.is_file()

    def config_path(self) -> Path:
        """The robot config, written by init-robot first when there is none for this URDF yet."""
        if self.origin == "masquerade":
            return self.path
        path = self.cached_config
        if not path.is_file():
            from masquerade.actions.init_robot import config_yaml, guess_config

            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # the config's comments say what was guessed
                guess = guess_config(self.path, path)
            atomic_write_text(path, config_yaml(guess))
            for stale in path.parent.glob(f"{self.name}-*.yaml"):  # configs of an older URDF or version
                if stale != path:
                    stale.unlink(missing_ok=True)
        return path


def _own_robots() -> list[NamedRobot]:
    with resources.as_file(resources.files("masquerade") / "data" / "robots") as folder:
        return [NamedRobot(path.stem, "masquerade", path) for path in sorted(folder.glob("*.yaml"))]


def example_robots_folder() -> Path | None:
    """example-robot-data's `robots` folder (found from the package's installed files), or None."""
    try:
        files = metadata.files(EXAMPLE_ROBOT_DATA) or []
    except metadata.PackageNotFoundError:
        return None
    package = next((f for f in files if f.name == "package.xml" and EXAMPLE_ROBOT_DATA in f.parts), None)
    return None if package is None else Path(str(package.locate())).parent / "robots"


def _example_robots() -> list[NamedRobot]:
    folder = example_robots_folder()
    if folder is None or not folder.is_dir():
        return []
    found = []
    for description in sorted(p for p in folder.iterdir() if p.is_dir()):
        name = description.name
        for suffix in FOLDER_SUFFIXES:
            name = name.removesuffix(suffix)
        urdfs = {path.stem: path for path in sorted(description.rglob("*.urdf"))}
        only = next(iter(urdfs.values())) if len(urdfs) == 1 else None
        urdf = only or urdfs.get(name) or urdfs.get(CHOSEN_URDFS.get(name, ""))
        if urdf is not None:
            found.append(NamedRobot(name, EXAMPLE_ROBOT_DATA, urdf))
    return found


def qibullet_robots_folder() -> Path | None:
    """qibullet's `robot_data` folder, or None (found, not imported: that would load pybullet)."""
    try:
        spec = importlib.util.find_spec(QIBULLET)
    except ImportError:  # a finder that refuses the name (an install without the dev tools)
        return None
    return None if spec is None or spec.origin is None else Path(spec.origin).parent / "robot_data"


def _qibullet_robots() -> list[NamedRobot]:
    folder = qibullet_robots_folder()
    return [] if folder is None else [NamedRobot(u.stem, QIBULLET, u) for u in sorted(folder.glob("*.urdf"))]


def named_robots() -> dict[str, NamedRobot]:
    """Every name that resolves on this machine; the project's own come first and win a clash, then
    example-robot-data's (with their meshes)."""
    robots: dict[str, NamedRobot] = {}
    for robot in _own_robots() + _example_robots() + _qibullet_robots():
        robots.setdefault(robot.name, robot)
    return robots


def named_robot_config(name: str) -> Path:
    """The config of a robot name; an unknown name is one line naming the choices."""
    robots = named_robots()
    if name not in robots:
        more = (
            "" if example_robots_folder() else f" (install {EXAMPLE_ROBOT_DATA} for TIAGo, Talos, iCub, ...)"
        )
        raise InputError(
            f"unknown robot {name!r}: give a robot config file or one of {', '.join(robots)}{more}"
        )
    return robots[name].config_path()
