"""The counterexample pages in a real headless browser (Debian's chromium and chromium-driver,
driven with Selenium): step through every frame with the buttons, the arrow keys, the slider
and the event list, and check the displayed step, rule, frame and highlighted event against the
trace's JSON; no request leaves the page and the console stays clean.

Skipped, with the reason, where no browser is installed; ``.ci/run`` installs it."""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import pytest
from test_html import FAIR_CYCLE, LEMMA16, THEOREM3, expected_rules, fresh_trace, robots_drawn

from verifier.report.html import page, trace_page

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1280,900"]


def _missing() -> str | None:
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    for path, pkg in ((CHROMIUM, "chromium"), (CHROMEDRIVER, "chromium-driver")):
        if not Path(path).exists():
            return f"no browser: {path} is missing (Debian package {pkg}; .ci/run installs it)"
    return None


@pytest.fixture(scope="module")
def browser():
    why = _missing()
    if why:
        pytest.skip(why)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="minmax-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for flag in FLAGS + [f"--user-data-dir={profile}"]:
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def open_page(driver, text: str, tmp_path: Path, name: str = "page.html"):
    f = tmp_path / name
    f.write_text(text, encoding="utf-8")
    driver.get_log("performance")  # drop what earlier pages logged
    driver.get_log("browser")
    driver.get(f.as_uri())
    return f.as_uri()


def requests_made(driver) -> set[str]:
    """The URLs the browser fetched from a network or a file since the last call (not its own
    chrome:// pages, nor data: URLs, which fetch nothing)."""
    urls = set()
    for entry in driver.get_log("performance"):
        msg = json.loads(entry["message"])["message"]
        if msg.get("method") == "Network.requestWillBeSent":
            url = msg["params"]["request"]["url"]
            if url.split(":", 1)[0] in ("http", "https", "ws", "wss", "ftp", "file"):
                urls.add(url)
    return urls


STATE_JS = """
function shown(e) { return e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden'; }
function idx(sel, attr) {
  return Array.prototype.filter.call(document.querySelectorAll(sel), shown).map(function (e) { return e.getAttribute(attr); });
}
var f = Array.prototype.filter.call(document.querySelectorAll('.frame'), shown);
return {frames: idx('.frame', 'data-index'), details: idx('.details', 'data-step'),
        current: Array.prototype.map.call(document.querySelectorAll('#events li.current'),
                                         function (e) { return [e.getAttribute('data-index'), e.getAttribute('aria-current')]; }),
        slider: document.getElementById('slider').value,
        svg: f.length ? f[0].querySelector('svg').outerHTML : ''};
"""


def check_step(driver, i: int, step: int, rule: str, config: list, controls: bool = True) -> None:
    """What the page displays is frame i: its step number and rule in the status line (when
    there is more than one frame), its picture with the robots of ``config`` (the only frame
    laid out), its table and its event highlighted."""
    if controls:
        assert driver.find_element("id", "step").text == str(step)
        assert driver.find_element("id", "rule").text == rule
    st = driver.execute_script(STATE_JS)
    assert st["frames"] == [str(i)] and st["details"] == [str(step)]
    assert st["current"] == [[str(i), "step"]] and st["slider"] == str(i)
    drawn = robots_drawn(st["svg"])
    assert sum(n for _, _, n in drawn) == len(config) and len(drawn) == len({tuple(p) for p in config})


@pytest.mark.parametrize("source", ["theorem-3", "fresh", "fair-cycle"])
def test_step_through_every_frame(browser, tmp_path, source):
    from selenium.webdriver.common.keys import Keys

    trace = fresh_trace() if source == "fresh" else json.loads((THEOREM3 if source == "theorem-3" else FAIR_CYCLE).read_text())
    uri = open_page(browser, trace_page(trace), tmp_path)
    events = trace["events"]
    steps = [0] + [e["step"] for e in events]
    rules = expected_rules(trace)
    configs = [trace["initial"]] + [e["configuration"] for e in events]
    n = len(events)
    body = browser.find_element("tag name", "body")
    nxt, prev = browser.find_element("id", "next"), browser.find_element("id", "prev")
    check_step(browser, 0, 0, "-", configs[0])
    assert not prev.is_enabled() and (nxt.is_enabled() or n == 0)
    for i in range(1, n + 1):  # forwards: the next button and the right arrow key in turn
        if i % 2:
            nxt.click()
        else:
            body.send_keys(Keys.ARROW_RIGHT)
        check_step(browser, i, steps[i], rules[i], configs[i])
    assert not nxt.is_enabled()
    assert "reached" in browser.find_element("id", "violation").get_attribute("class")
    body.send_keys(Keys.ARROW_RIGHT)  # past the end: stays
    check_step(browser, n, steps[n], rules[n], configs[n])
    for i in range(n - 1, max(n - 4, -1), -1):  # backwards: the left arrow key and the button
        (body.send_keys(Keys.ARROW_LEFT) if i % 2 else prev.click())
        check_step(browser, i, steps[i], rules[i], configs[i])
    assert "reached" not in (browser.find_element("id", "violation").get_attribute("class") or "")
    body.send_keys(Keys.HOME)
    check_step(browser, 0, 0, "-", configs[0])
    slider = browser.find_element("id", "slider")
    slider.send_keys(Keys.ARROW_RIGHT)  # the slider itself, by keyboard: one step
    check_step(browser, 1 if n else 0, steps[min(1, n)], rules[min(1, n)], configs[min(1, n)])
    j = n // 2
    browser.find_element("css selector", f'#events li[data-index="{j}"]').click()  # the event list
    check_step(browser, j, steps[j], rules[j], configs[j])
    assert trace["message"] in browser.find_element("id", "violation").text
    assert requests_made(browser) <= {uri}
    assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []


def test_link_to_a_step(browser, tmp_path):
    trace = json.loads(THEOREM3.read_text())
    open_page(browser, trace_page(trace), tmp_path)
    browser.get(browser.current_url + "#step-7")
    browser.refresh()
    check_step(browser, 7, 7, expected_rules(trace)[7], trace["events"][6]["configuration"])


def test_configuration_page(browser, tmp_path):
    rec = json.loads(LEMMA16.read_text())
    uri = open_page(browser, page(rec), tmp_path)
    check_step(browser, 0, 0, "-", rec["robots"], controls=False)
    assert not browser.find_element("id", "controls").is_displayed()  # one frame: nothing to step
    text = browser.find_element("tag name", "body").text
    assert "the hypothesis holds and the conclusion fails" in text and rec["statement"] in text
    assert requests_made(browser) <= {uri}
    assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []
