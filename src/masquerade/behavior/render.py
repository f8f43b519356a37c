"""Drawings of a behaviour database, so anyone can inspect a persona's state machine.

Every drawing starts from the same edge weights: for a pair of states, the number of observations
(probability-weighted) that lead from one to the other.
"""

from __future__ import annotations

import html
import math
from collections import defaultdict

from masquerade.behavior.database import BehaviorDatabase
from masquerade.vocabulary import Vocabulary

Edges = dict[tuple[str, str], float]


def edge_weights(database: BehaviorDatabase, vocabulary: Vocabulary) -> Edges:
    edges: Edges = defaultdict(float)
    for state in database.states:
        for observation in vocabulary.observation_keys:
            for target, p in database.distribution(state.name, observation).items():
                edges[(state.name, target)] += p
    return dict(edges)


def _weight(value: float) -> str:
    return f"{value:g}" if value == int(value) else f"{value:.1f}"


def to_mermaid(database: BehaviorDatabase, vocabulary: Vocabulary) -> str:
    lines = ["stateDiagram-v2", f"    [*] --> {database.initial_state}"]
    for state in database.states:
        lines.append(f"    {state.name} : {state.motion} + {state.face}")
    for (source, target), weight in edge_weights(database, vocabulary).items():
        lines.append(f"    {source} --> {target} : {_weight(weight)} obs")
    return "\n".join(lines) + "\n"


def _dot_string(text: str) -> str:
    """A Graphviz quoted string: a persona's name is free text and may hold quotes or backslashes."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ")
    return f'"{escaped}"'


def to_dot(database: BehaviorDatabase, vocabulary: Vocabulary) -> str:
    lines = [
        f"digraph {_dot_string(database.persona.name)} {{",
        "  rankdir=LR;",
        "  node [shape=box, style=rounded];",
    ]
    for state in database.states:
        peripheries = 2 if state.name == database.initial_state else 1
        label = f"{state.name}\\n{state.motion} + {state.face}"
        lines.append(f'  "{state.name}" [label="{label}", peripheries={peripheries}];')
    for (source, target), weight in edge_weights(database, vocabulary).items():
        lines.append(
            f'  "{source}" -> "{target}" [label="{_weight(weight)}", penwidth={1 + math.log1p(weight):.2f}];'
        )
    lines.append("}")
    return "\n".join(lines) + "\n"


def table_rows(database: BehaviorDatabase, vocabulary: Vocabulary) -> list[tuple[str, str, str, str]]:
    """(state, motion, face, next states by number of observations) for each state."""
    edges = edge_weights(database, vocabulary)
    rows = []
    for state in database.states:
        outgoing = sorted(((w, t) for (s, t), w in edges.items() if s == state.name), reverse=True)
        summary = ", ".join(f"{target}×{_weight(weight)}" for weight, target in outgoing)
        name = f"{state.name} (initial)" if state.name == database.initial_state else state.name
        rows.append((name, state.motion, state.face, summary))
    return rows


def to_html(database: BehaviorDatabase, vocabulary: Vocabulary) -> str:
    """A self-contained page: the graph as inline SVG and every transition in a table per state."""
    names = [s.name for s in database.states]
    size, radius = 640, 240
    centre = size / 2
    position = {
        name: (
            centre + radius * math.cos(2 * math.pi * i / len(names) - math.pi / 2),
            centre + radius * math.sin(2 * math.pi * i / len(names) - math.pi / 2),
        )
        for i, name in enumerate(names)
    }
    edges = edge_weights(database, vocabulary)
    heaviest = max(edges.values())
    svg = [
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {size} {size}" width="{size}" height="{size}">',
        '<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="9" markerHeight="9" '
        'markerUnits="userSpaceOnUse" '
        'orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#555"/></marker></defs>',
    ]
    for (source, target), weight in edges.items():
        (x1, y1), (x2, y2) = position[source], position[target]
        width = 0.5 + 5 * weight / heaviest
        title = (
            f"<title>{html.escape(source)} → {html.escape(target)}: {_weight(weight)} observations</title>"
        )
        if source == target:
            svg.append(
                f'<circle cx="{x1:.1f}" cy="{y1 - 38:.1f}" r="16" fill="none" stroke="#999" '
                f'stroke-width="{width:.2f}">{title}</circle>'
            )
            continue
        dx, dy = x2 - x1, y2 - y1
        length = math.hypot(dx, dy)
        sx, sy = x1 + dx / length * 48, y1 + dy / length * 24
        ex, ey = x2 - dx / length * 48, y2 - dy / length * 24
        bend_x, bend_y = (sx + ex) / 2 - dy * 0.12, (sy + ey) / 2 + dx * 0.12
        svg.append(
            f'<path d="M{sx:.1f},{sy:.1f} Q{bend_x:.1f},{bend_y:.1f} {ex:.1f},{ey:.1f}" fill="none" '
            f'stroke="#555" stroke-opacity="0.7" stroke-width="{width:.2f}" marker-end="url(#arrow)">{title}</path>'
        )
    for state in database.states:
        x, y = position[state.name]
        stroke = 3 if state.name == database.initial_state else 1
        svg.append(
            f'<g><rect x="{x - 62:.1f}" y="{y - 20:.1f}" width="124" height="40" rx="10" fill="#eef4ff" '
            f'stroke="#234" stroke-width="{stroke}"/><text x="{x:.1f}" y="{y - 3:.1f}" text-anchor="middle" '
            f'font-size="12" font-family="sans-serif">{html.escape(state.name)}</text><text x="{x:.1f}" '
            f'y="{y + 12:.1f}" text-anchor="middle" font-size="10" fill="#456" font-family="sans-serif">'
            f"{html.escape(state.face)}</text></g>"
        )
    svg.append("</svg>")
    sections = []
    for state in database.states:
        cells = "".join(
            f"<tr><td>{html.escape(o)}</td><td>{html.escape(_describe(database.distribution(state.name, o)))}</td></tr>"
            for o in vocabulary.observation_keys
        )
        sections.append(
            f"<details><summary>{html.escape(state.name)}: {html.escape(state.motion)} + "
            f"{html.escape(state.face)}</summary><table><tr><th>observation</th><th>next state</th></tr>"
            f"{cells}</table></details>"
        )
    title = html.escape(database.persona.name)
    return (
        f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{title}: behaviour</title>'
        "<style>body{font-family:sans-serif;margin:2em;max-width:60em}td,th{padding:2px 8px;text-align:left;"
        "font-size:13px}tr:nth-child(even){background:#f4f4f4}summary{cursor:pointer;margin:4px 0}</style>"
        f"</head><body><h1>{title}</h1><p>{html.escape(database.persona.description)}</p>"
        f"<p>Initial state: <b>{html.escape(database.initial_state)}</b>. Edge width: number of observations "
        f"that lead from one state to the other.</p>{''.join(svg)}<h2>Transitions</h2>{''.join(sections)}"
        "</body></html>\n"
    )


def _describe(row: dict[str, float]) -> str:
    if len(row) == 1:
        return next(iter(row))
    return ", ".join(f"{name} {p:.2f}" for name, p in sorted(row.items(), key=lambda item: -item[1]))
