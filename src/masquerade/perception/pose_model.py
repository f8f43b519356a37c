"""The MediaPipe Pose Landmarker model (`.task`): where the sources find it, and how to build it offline.

A Pose Landmarker `.task` is a zip of two TFLite networks, `pose_detector.tflite` and
`pose_landmarks_detector.tflite`, each with TFLite metadata telling the Tasks API how to normalise
the input image. The mediapipe 0.10.14–0.10.21 wheels on the package index carry both networks (for
the legacy Pose solution) without that metadata: `build_pose_model` adds it and bundles them, so the
camera path needs nothing but the package index.
"""

from __future__ import annotations

import io
import subprocess
import sys
import tempfile
import urllib.request
import zipfile
from pathlib import Path

from masquerade.io import InputError, atomic_write_bytes
from masquerade.perception.native_logs import quiet_native_logs
from masquerade.perception.sources import require

MODEL_NAME = "pose_landmarker_full.task"
OFFICIAL_URL = (
    "https://storage.googleapis.com/mediapipe-models/pose_landmarker/pose_landmarker_full/float16/latest/"
    + MODEL_NAME
)
# The last wheels that carry the networks; any platform's wheel has the same two files.
WHEEL_REQUIREMENT = "mediapipe==0.10.21"
WHEEL_PLATFORM = ("--python-version", "3.11", "--platform", "manylinux_2_28_x86_64")
# bundle entry → (file inside the wheel, input mean, input std): the detector takes [-1, 1], the
# landmark network [0, 1], as in the legacy solution's graphs.
NETWORKS = {
    "pose_detector.tflite": ("mediapipe/modules/pose_detection/pose_detection.tflite", 127.5, 127.5),
    "pose_landmarks_detector.tflite": (
        "mediapipe/modules/pose_landmark/pose_landmark_full.tflite",
        0.0,
        255.0,
    ),
}
ALIGNMENT = 64  # stored entries start on 64-byte boundaries, so the Tasks API can map them in place


def default_model_path() -> Path:
    """The user cache (XDG_CACHE_HOME on Linux), where `pose-model build` writes and sources look."""
    import platformdirs

    return platformdirs.user_cache_path("masquerade") / MODEL_NAME


def find_pose_model(pose_model: Path | str | None) -> Path:
    """The given model, else the cached one; the error says how to get one."""
    if pose_model is not None:
        path = Path(pose_model)
        if not path.is_file():
            raise InputError(f"{path}: no such pose model (a MediaPipe .task file)")
        return path
    path = default_model_path()
    if not path.is_file():
        raise InputError(
            f"no pose model at {path}: run `masquerade pose-model build` (offline, from the mediapipe "
            "wheel on the package index), or pass --pose-model FILE.task"
        )
    return path


def with_metadata(network: bytes, name: str, mean: float, std: float) -> bytes:
    """The network with TFLite metadata naming its input an RGB image normalised by (x − mean) / std.

    Written with the flatbuffer schema classes mediapipe ships, not its `metadata_writers`: those
    import a native module (`_pywrap_metadata_version`) that mediapipe 1.x wheels no longer carry.
    This is what their `MetadataPopulator` does, for the one kind of metadata the Tasks API needs here.
    """
    import flatbuffers
    from mediapipe.tasks.metadata import metadata_schema_py_generated as meta
    from mediapipe.tasks.metadata import schema_py_generated as tflite

    model = tflite.ModelT.InitFromObj(tflite.Model.GetRootAsModel(network, 0))
    graph = model.subgraphs[0]
    image = meta.TensorMetadataT()
    image.name, image.description = "image", "Input image to be processed."
    image.content = meta.ContentT()
    image.content.contentPropertiesType = meta.ContentProperties.ImageProperties
    image.content.contentProperties = meta.ImagePropertiesT()
    image.content.contentProperties.colorSpace = meta.ColorSpaceType.RGB
    normalise = meta.ProcessUnitT()
    normalise.optionsType = meta.ProcessUnitOptions.NormalizationOptions
    normalise.options = meta.NormalizationOptionsT()
    normalise.options.mean, normalise.options.std = [mean], [std]
    image.processUnits = [normalise]
    image.stats = meta.StatsT()
    image.stats.min, image.stats.max = [(0.0 - mean) / std], [(255.0 - mean) / std]
    outputs = []
    for index in graph.outputs:
        output = meta.TensorMetadataT()
        output.name = graph.tensors[index].name
        outputs.append(output)
    subgraph = meta.SubGraphMetadataT()
    subgraph.inputTensorMetadata, subgraph.outputTensorMetadata = [image], outputs
    metadata = meta.ModelMetadataT()
    metadata.name = name
    metadata.description = f"{name} (MediaPipe, Apache-2.0), metadata added for the Tasks API"
    metadata.subgraphMetadata = [subgraph]
    metadata.minParserVersion = "1.0.0"  # image properties and normalisation are 1.0.0 features
    builder = flatbuffers.Builder(0)
    builder.Finish(metadata.Pack(builder), b"M001")

    buffer = tflite.BufferT()
    buffer.data = builder.Output()
    model.metadata = [m for m in model.metadata or [] if m.name != b"TFLITE_METADATA"]
    model.buffers.append(buffer)
    entry = tflite.MetadataT()
    entry.name, entry.buffer = "TFLITE_METADATA", len(model.buffers) - 1
    model.metadata.append(entry)
    builder = flatbuffers.Builder(0)
    builder.Finish(model.Pack(builder), b"TFL3")
    return bytes(builder.Output())


def bundle(wheel: Path) -> bytes:
    """The `.task` bytes from a mediapipe wheel that carries the Pose networks."""
    from mediapipe.tasks.python.metadata.metadata_writers.model_asset_bundle_utils import AlignZipFile

    try:
        with zipfile.ZipFile(wheel) as archive:
            networks = {entry: archive.read(member) for entry, (member, _, _) in NETWORKS.items()}
    except KeyError as error:
        raise InputError(f"{wheel}: no {error.args[0]} (use a mediapipe 0.10.14–0.10.21 wheel)") from None
    except (OSError, zipfile.BadZipFile) as error:
        raise InputError(f"{wheel}: not a wheel ({error})") from None
    out = io.BytesIO()
    with AlignZipFile(out, mode="w", alignment=ALIGNMENT) as task:
        for entry, (_, mean, std) in NETWORKS.items():
            task.writestr(entry, with_metadata(networks[entry], entry.removesuffix(".tflite"), mean, std))
    return out.getvalue()


def check_loads(task: bytes) -> None:
    """Open the bundle in the Tasks API and run it once, or fail naming what went wrong."""
    import numpy as np

    mp = require("mediapipe", "camera")
    vision = mp.tasks.vision
    options = vision.PoseLandmarkerOptions(base_options=mp.tasks.BaseOptions(model_asset_buffer=task))
    try:
        with quiet_native_logs(), vision.PoseLandmarker.create_from_options(options) as landmarker:
            landmarker.detect(
                mp.Image(image_format=mp.ImageFormat.SRGB, data=np.zeros((64, 64, 3), np.uint8))
            )
    except (RuntimeError, ValueError) as error:
        raise InputError(f"the built pose model does not load: {error}") from None


def fetch_wheel(directory: Path) -> Path:
    """Download the wheel with pip from the configured package index (no dependencies)."""
    command = [sys.executable, "-m", "pip", "download", "--no-deps", "--only-binary=:all:", *WHEEL_PLATFORM]
    done = subprocess.run(
        [*command, "--dest", str(directory), WHEEL_REQUIREMENT], capture_output=True, text=True, check=False
    )
    wheels = sorted(directory.glob("mediapipe-*.whl"))
    if done.returncode != 0 or not wheels:
        last = (done.stderr.strip().splitlines() or ["no wheel downloaded"])[-1]
        raise InputError(f"pip could not download {WHEEL_REQUIREMENT}: {last}; give --from-wheel FILE")
    return wheels[0]


def build_pose_model(output: Path | None = None, wheel: Path | None = None) -> Path:
    """Build the `.task` from `wheel` (fetched when None), check it loads, write it atomically."""
    output = output or default_model_path()
    if wheel is None:
        with tempfile.TemporaryDirectory() as directory:
            task = bundle(fetch_wheel(Path(directory)))
    else:
        task = bundle(wheel)
    check_loads(task)
    atomic_write_bytes(output, task)
    return output


def fetch_official(output: Path | None = None, url: str = OFFICIAL_URL) -> Path:
    """Download Google's published model instead (needs the internet), checked and written atomically."""
    output = output or default_model_path()
    try:
        with urllib.request.urlopen(url, timeout=60) as response:
            task = response.read()
    except OSError as error:
        raise InputError(
            f"cannot download {url} ({error}); `masquerade pose-model build` works offline"
        ) from None
    check_loads(task)
    atomic_write_bytes(output, task)
    return output
