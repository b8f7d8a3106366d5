"""The pictures show who pushes what, thrust against need,
breakdowns and the last events, from one reused figure."""

from __future__ import annotations

from pathlib import Path

import pytest

from ltlkit.spec import load_mission
from sim import simulate

SPECS = Path(__file__).resolve().parents[1] / "specs"

pytest.importorskip("matplotlib")


@pytest.fixture(scope="module")
def story():
    return simulate(load_mission(SPECS / "box_pushing.toml"), seed=0, frame_interval=0.5)


def test_frames_record_who_works_on_which_box(story) -> None:
    at = {e: t for t, e in story.trace}
    pushing = [f for f in story.frames if at["R1R3 on D2"] < f.time < at["D2 to 3"]]
    assert pushing
    for f in pushing:
        assert {(i, k, p) for i, k, p in f.links if k == 1} == {(0, 1, "push"), (2, 1, "push")}
    assert story.thrusts == (2.0, 3.0, 5.0) and story.needs == (2.0, 6.0, 4.0)


def test_a_frame_shows_thrust_against_need_and_the_last_events(story) -> None:
    from sim.render import CAPTION_EVENTS, Scene

    scene = Scene(story)
    at = {e: t for t, e in story.trace}
    frame = next(f for f in story.frames if f.time > at["R1R3 on D2"] + 1.0)
    for f in story.frames:
        scene.draw(f)
        if f is frame:
            break
    force = scene.forces[1]
    assert force.get_visible() and force.get_text() == "7 / 6 N"
    assert force.get_color() == "#2ca02c"  # 7 N > 6 N: it moves
    assert len(scene.pushing.get_segments()) == 2  # R1 and R3 on D2
    caption = scene.caption.get_text()
    assert caption.endswith("R1R3 on D2") and caption.count(";") == CAPTION_EVENTS - 1
    image = scene.image()
    assert image.size == scene.canvas.get_width_height()


def test_a_broken_robot_is_marked() -> None:
    from sim.render import Scene

    r = simulate(load_mission(SPECS / "box_pushing.toml"), seed=1, failures=True,
                 frame_interval=0.5)  # fmt: skip
    broken = [f for f in r.frames if f.broken]
    assert broken, "seed 1 has a breakdown"
    scene = Scene(r)
    for f in r.frames:
        scene.draw(f)
        if f is broken[0]:
            break
    xs, ys = scene.crosses.get_data()
    assert [(x, y) for x, y in zip(xs, ys, strict=True)] == [
        broken[0].robots[i] for i in broken[0].broken
    ]
    # the broken robot's thrust no longer counts against the need
    (k,) = {k for i, k, _ in broken[0].links if i in broken[0].broken}
    team = [i for i, j, p in broken[0].links if j == k and p != "travel"]
    expected = sum(r.thrusts[i] for i in team if i not in broken[0].broken)
    assert scene.forces[k].get_text() == f"{expected:g} / {r.needs[k]:g} N"


def test_the_gif_is_written_from_the_canvas(story, tmp_path: Path) -> None:
    from PIL import Image

    from sim.render import render_gif

    path = render_gif(story, tmp_path / "run.gif", limit=12)
    with Image.open(path) as gif:
        assert gif.n_frames == 12
