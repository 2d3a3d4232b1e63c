"""Stick input leaves the page on the key event (issue 16's stick → state target, ≤ 50 ms): a drawn
frame takes 30–50 ms with software WebGL, and the page used to send a key's sticks only at the next
one. Keys held or repeated do not flood the socket, and a newer stick value is never followed by
an older one."""

from __future__ import annotations

import time

import pytest

from web_util import focus_view, open_page

# Every message the page sends, with its time (performance.now(), ms), parsed.
SEND_LOG = """window.__sent = [];
const send = WebSocket.prototype.send;
WebSocket.prototype.send = function (data) {
  window.__sent.push({ t: performance.now(), msg: JSON.parse(data) });
  return send.call(this, data);
};"""

# Listeners of the test's, added after the page's own: they run after the page has handled the
# same event and note the last stick message sent by then.
WATCH_KEYS = """() => {
  const lastManual = () => [...window.__sent].reverse().find((m) => m.msg.type === "manual");
  window.__at = {};
  for (const kind of ["keydown", "keyup"]) {
    window.addEventListener(kind, (e) => {
      if (e.key !== "q" || e.repeat) return;
      const m = lastManual();
      window.__at[kind] = { event_t: e.timeStamp, yaw_rate: m.msg.yaw_rate, seq: m.msg.seq, sent_t: m.t };
    });
  }
}"""


@pytest.fixture
def page(browser, base):
    with open_page(browser, base, init_script=SEND_LOG) as pg:
        yield pg


def manual_messages(page) -> list[dict]:
    return page.evaluate("window.__sent.filter((m) => m.msg.type === 'manual')")


def test_a_yaw_key_sends_its_stick_within_its_own_key_event(page):
    focus_view(page)
    page.evaluate(WATCH_KEYS)
    page.keyboard.down("q")
    time.sleep(0.5)
    page.keyboard.up("q")
    page.wait_for_function("window.__at.keydown && window.__at.keyup", timeout=10_000)
    at = page.evaluate("window.__at")
    # by the time the key event was handled, its stick had left: yaw left on the way down, none on the way up
    assert at["keydown"]["yaw_rate"] == 1.0, at
    assert at["keyup"]["yaw_rate"] == 0.0, at
    assert at["keydown"]["sent_t"] >= at["keydown"]["event_t"] and at["keyup"]["sent_t"] >= at["keyup"]["event_t"]
    # and the state that carries it arrives: the page's latency figure starts at the key event
    seq = at["keyup"]["seq"]
    page.wait_for_function(f"gustlab.state.input_seq >= {seq}", timeout=10_000)


def test_held_and_repeated_keys_do_not_flood_and_the_newest_sticks_come_last(page):
    focus_view(page)
    n0 = len(manual_messages(page))
    t0 = time.monotonic()
    page.keyboard.down("q")
    for _ in range(20):  # the keyboard's auto-repeat: keydown again and again while held
        page.keyboard.down("q")
        time.sleep(0.05)
    page.keyboard.up("q")
    held_s = time.monotonic() - t0
    for _ in range(10):  # fast taps, down and up a few ms apart (the gap limit defers some to a frame)
        page.keyboard.press("q")
        page.keyboard.press("e")
    time.sleep(0.6)
    sent = manual_messages(page)[n0:]
    # held: one message down, one up, the 250 ms keep-alive between; taps: at most two per tap
    during_hold = [m for m in sent if m["t"] <= sent[0]["t"] + held_s * 1000]
    assert len(during_hold) <= 2 + held_s / 0.25 + 2, len(during_hold)
    assert len(sent) <= len(during_hold) + 40 + 4, len(sent)
    seqs = [m["msg"]["seq"] for m in sent]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)  # in order, each once
    assert sent[-1]["msg"]["yaw_rate"] == 0.0  # every key is up: the last sticks sent say so
    page.wait_for_function(f"gustlab.state.input_seq >= {seqs[-1]}", timeout=10_000)
