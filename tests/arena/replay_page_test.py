#!/usr/bin/python3
"""The replay page (`arena view`, arena/report/replay_page.h) in a real browser: Debian's
headless Chromium driven by python3-selenium (both installed by scripts/setup).

The page of a shipped scenario's log (scenarios/tactic_shoot.json: yellow's robot 1 shoots and
scores, yellow perceives and acts) is opened from file:// at a device pixel ratio of 2, and:
  - the data the page decodes is the log's (ticks, ball and robots in mm, at a few frames);
  - no console error is logged and the canvas is drawn at the device pixel ratio;
  - "next goal" seeks to the goal's frame, where the score shown is 1 : 0 (0 : 0 a frame before);
  - frames stepped with the arrow key move the frame and the URL fragment by one each, and the
    canvas pixels at each robot's true position are its team's colour;
  - switching yellow's belief on changes the canvas, switching it off restores it;
  - the labels of every fourth frame stay inside the walls and do not overlap each other;
  - a link with #frame=K opens at frame K; playing at 8x advances, and no faster than 8x.

Usage: replay_page_test.py --arena build/arena
"""
import argparse
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
SCENARIO = ROOT / "scenarios" / "tactic_shoot.json"
YELLOW = (0xF5, 0xD9, 0x0A)
BLUE = (0x2F, 0x6F, 0xDE)


def fail(message):
    print(f"replay_page_test: FAIL: {message}")
    sys.exit(1)


START = time.monotonic()


def check(condition, message):
    if not condition:
        fail(message)
    print(f"ok   {time.monotonic() - START:5.1f} s  {message}")


def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        fail("python3-selenium is not installed (run scripts/setup)")
    chromium = shutil.which("chromium")
    driver = shutil.which("chromedriver")
    if not chromium or not driver:
        fail("chromium and chromium-driver are not installed (run scripts/setup)")
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ["--headless=new", "--window-size=1280,900", "--force-device-scale-factor=2",
                 "--disable-gpu", "--no-first-run", "--disable-dev-shm-usage"]:
        options.add_argument(flag)
    if os.geteuid() == 0:
        options.add_argument("--no-sandbox")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(driver), options=options)


def make_page(arena, folder):
    out = folder / "run"
    subprocess.run([arena, "scenario", str(SCENARIO), "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    page = folder / "page.html"
    subprocess.run([arena, "view", str(out / "log.jsonl"), "--out", str(page)], check=True,
                   stdout=subprocess.DEVNULL)
    return page


def mm(metres):
    """Metres to the page's millimetres as the arena rounds them (half away from zero)."""
    v = metres * 1000
    return int(math.copysign(math.floor(abs(v) + 0.5), v))


def canvas_digest(d):
    return d.execute_script(
        "const c = document.getElementById('field');"
        "const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
        "let h = 0; for (let i = 0; i < data.length; ++i) h = (Math.imul(h, 31) + data[i]) | 0;"
        "return h;")


def pixel(d, x, y):
    return d.execute_script(
        "const c = document.getElementById('field').getContext('2d');"
        "return Array.from(c.getImageData(arguments[0], arguments[1], 1, 1).data);", x, y)


def near(rgb, want, tolerance=12):
    return all(abs(a - b) <= tolerance for a, b in zip(rgb, want))


def wait_loaded(d):
    for _ in range(100):
        if d.execute_script("return typeof window.replay === 'object';"):
            return
        time.sleep(0.05)
    fail("the page did not start (window.replay missing)")


def run(d, page):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    d.get(page.as_uri())
    wait_loaded(d)
    frames = d.execute_script("return replay.frames;")
    check(frames == 121, f"the page holds the log's 121 frames (got {frames})")
    dpr = d.execute_script("return window.devicePixelRatio;")
    size = d.execute_script("const c = document.getElementById('field');"
                            "return [c.width, c.getBoundingClientRect().width];")
    check(dpr == 2 and abs(size[0] - 2 * size[1]) <= 1,
          f"the canvas is drawn at the device pixel ratio (ratio {dpr}, {size[0]} px for "
          f"{size[1]} CSS px)")

    # The page's data decoded in the browser is the log's: ticks, ball and robots in mm.
    lines = (page.parent / "run" / "log.jsonl").read_text().splitlines()[1:]
    for k in [0, 1, 2, 44, 90, 120]:
        line = json.loads(lines[k])
        want = [[0 if r["team"] == "yellow" else 1, r["id"], mm(r["x"]), mm(r["y"])]
                for r in line["robots"]]
        got = [[r["team"], r["id"], r["x"], r["y"]]
               for r in d.execute_script("return replay.robots(arguments[0]);", k)]
        ball = d.execute_script("return replay.ball(arguments[0]);", k)
        tick = d.execute_script("return replay.tick(arguments[0]);", k)
        check(got == want and tick == line["tick"] and
              ball == [mm(line["ball"]["x"]), mm(line["ball"]["y"])],
              f"frame {k}: tick, ball and robots in the page are the log's ({tick}, {ball}, {got})")

    goals = d.execute_script("return replay.goals;")
    check(len(goals) == 1, f"the timeline has the scenario's one goal (got {goals})")
    d.find_element(By.ID, "next-goal").click()
    k = d.execute_script("return replay.frame();")
    score = d.find_element(By.ID, "score").text
    check(k == goals[0] and score == "1 : 0",
          f"next goal seeks to frame {goals[0]} and shows 1 : 0 (frame {k}, score '{score}')")
    d.execute_script("replay.seek(arguments[0]);", goals[0] - 1)
    score = d.find_element(By.ID, "score").text
    check(score == "0 : 0", f"a frame before the goal the score is 0 : 0 (got '{score}')")

    # Robots without the debug drawing over them: the pixels are the robot's own.
    d.find_element(By.ID, "plans").click()
    d.execute_script("replay.seek(10);")
    body = d.find_element(By.TAG_NAME, "body")
    for step in range(1, 4):
        body.send_keys(Keys.ARROW_RIGHT)
        k = d.execute_script("return replay.frame();")
        hash_ = d.execute_script("return location.hash;")
        check(k == 10 + step and hash_ == f"#frame={k}",
              f"the right arrow steps to frame {10 + step} and the fragment says so ({k}, {hash_})")
        robots = d.execute_script("return replay.robots();")
        radius = d.execute_script("return replay.robotRadiusPx();")
        for r in robots:
            # 0.6 radius behind the centre (canvas y is down): clear of the heading mark and id.
            cx, cy = d.execute_script("return replay.devicePixel(arguments[0], arguments[1]);",
                                      r["x"], r["y"])
            px = round(cx - 0.6 * radius * math.cos(r["theta"]))
            py = round(cy + 0.6 * radius * math.sin(r["theta"]))
            rgb = pixel(d, px, py)[:3]
            want = YELLOW if r["team"] == 0 else BLUE
            check(near(rgb, want), f"frame {k}: the canvas at {'yellow' if r['team'] == 0 else 'blue'} "
                  f"robot {r['id']}'s true position is its colour ({rgb})")

    before = canvas_digest(d)
    d.find_element(By.ID, "belief-yellow").click()
    on = canvas_digest(d)
    d.find_element(By.ID, "belief-yellow").click()
    off = canvas_digest(d)
    check(on != before and off == before,
          "switching yellow's belief on changes the canvas and switching it off restores it")
    d.find_element(By.ID, "plans").click()

    bad = d.execute_script("""
      const bad = [];
      for (let k = 0; k < replay.frames; k += 4) {
        replay.seek(k);
        const {boxes, bounds} = replay.labelBoxes();
        boxes.forEach((b, i) => {
          if (b.x < bounds.x - 1e-6 || b.y < bounds.y - 1e-6 || b.x + b.w > bounds.x + bounds.w + 1e-6 ||
              b.y + b.h > bounds.y + bounds.h + 1e-6) bad.push(`frame ${k}: label ${i} outside`);
          for (let j = 0; j < i; ++j) {
            const o = boxes[j];
            const w = Math.min(b.x + b.w, o.x + o.w) - Math.max(b.x, o.x);
            const h = Math.min(b.y + b.h, o.y + o.h) - Math.max(b.y, o.y);
            if (w > 1e-6 && h > 1e-6) bad.push(`frame ${k}: labels ${j} and ${i} overlap`);
          }
        });
      }
      return bad;""")
    check(not bad, f"in every fourth frame the labels stay inside the walls and apart ({bad[:3]})")
    crowded = d.execute_script("""
      const bounds = {x: 0, y: 0, w: 400, h: 300};
      const requests = [];
      for (let i = 0; i < 6; ++i) requests.push({x: 395, y: 5 + 10 * i, radius: 10, gap: 3, w: 120, h: 15});
      const boxes = replay.placeLabels(requests, bounds, []);
      let ok = true;
      boxes.forEach((b, i) => {
        ok = ok && b.x >= 0 && b.y >= 0 && b.x + b.w <= 400 && b.y + b.h <= 300;
        for (let j = 0; j < i; ++j) {
          const o = boxes[j];
          if (Math.min(b.x + b.w, o.x + o.w) > Math.max(b.x, o.x) &&
              Math.min(b.y + b.h, o.y + o.h) > Math.max(b.y, o.y)) ok = false;
        }
      });
      return ok;""")
    check(crowded, "six labels crowded into a corner are placed inside and apart")

    d.get(page.as_uri() + "#frame=57")
    d.refresh()
    wait_loaded(d)
    k = d.execute_script("return replay.frame();")
    check(k == 57, f"a link with #frame=57 opens at frame 57 (got {k})")

    # Played at 8x from frame 0 until frame 40 (or 10 s): it gets there, and no faster than 8x
    # allows. A loaded machine delays animation frames, so only the upper bound is tight.
    played = d.execute_async_script("""
      const done = arguments[arguments.length - 1];
      replay.seek(0);
      const speed = document.getElementById('speed');
      speed.value = '8';
      speed.dispatchEvent(new Event('change'));
      document.getElementById('play').click();
      const t0 = performance.now();
      const poll = setInterval(() => {
        const elapsed = performance.now() - t0;
        if (replay.frame() >= 40 || elapsed > 10000) {
          clearInterval(poll);
          document.getElementById('play').click();
          done([replay.frame(), elapsed]);
        }
      }, 5);""")
    fastest = 8 * 30 * played[1] / 1000
    check(played[0] >= 40 and played[0] <= 1.2 * fastest + 2,
          f"playing at 8x reaches frame 40 no faster than 8 x 30 frames a second "
          f"({played[0]} frames in {played[1]:.0f} ms, at most {fastest:.0f} at 8x)")

    errors = [e for e in d.get_log("browser") if e.get("level") == "SEVERE"]
    check(not errors, f"no console error ({errors[:3]})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--arena", required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="stp_arena_replay_") as folder:
        page = make_page(args.arena, pathlib.Path(folder))
        print(f"page written in {time.monotonic() - START:.1f} s")
        d = browser()
        print(f"browser started at {time.monotonic() - START:.1f} s")
        try:
            run(d, page)
        finally:
            d.quit()
    print("replay_page_test: all checks passed")


if __name__ == "__main__":
    main()
