// The page's pointer: mouse, wheel and touch on the canvas, handed to the page's input queue
// (ui/input_queue.hpp, through main.cpp's shadestep_pointer) instead of emscripten's GLFW,
// which reports a tap at the previous tap's place and a wheel notch as 100 raw pixels.
//   mouse          its moves, presses and releases as they come (a press a frame after its move)
//   wheel          in notches: deltaY 100 pixels (Chrome's notch), 3 lines or 1/8 page a notch;
//                  a touchpad's two-finger drag sends small deltas: a fraction of a notch
//   tap            one finger down and up before kLongPressMs without moving kSlop: one click where
//                  the finger was (the place first, then the press, then the release)
//   long-press     a finger held still kLongPressMs: a click there, as a tap (a pixel is picked)
//   swipe          one finger moved past kSlop: over the stage, a drag (it pans, as the mouse's
//                  left drag); elsewhere, the wheel under the finger (the panel scrolls with it)
//   pinch          two fingers: the wheel at their midpoint, a notch per 1.2 of their distance's
//                  ratio (the stage zooms about it, as the wheel does)
// No compatibility mouse events follow a touch (preventDefault), and the browser neither
// scrolls nor zooms the page (touch-action: none).
(function () {
  "use strict";
  const kSlop = 10;            // CSS pixels a finger may wander and still tap
  const kLongPressMs = 550;
  const kSwipePixelsPerNotch = 60;  // about ImGui's scroll of one notch at the desk's text size
  const kPinchPerNotch = Math.log(1.2);  // the stage's zoom per notch (ui/stage.hpp)
  const canvas = document.getElementById("canvas");
  if (!canvas) return;
  canvas.style.touchAction = "none";

  const MOVE = 0, PRESS = 1, RELEASE = 2, WHEEL = 3, LEAVE = 4;
  function send(kind, a, b) {
    if (typeof Module === "undefined" || !Module.calledRun || !Module._shadestep_pointer) return;
    Module._shadestep_pointer(kind, a, b);
    if (Module._shadestep_wake) Module._shadestep_wake();  // the page draws while something changes
  }
  // The canvas's coordinates (its backing pixels, as emscripten's GLFW computes them).
  function place(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    return [(clientX - r.left) * (canvas.width / r.width), (clientY - r.top) * (canvas.height / r.height)];
  }
  function stageRect() {
    if (typeof Module === "undefined" || !Module._shadestep_stage_rect) return null;
    const v = Module.UTF8ToString(Module._shadestep_stage_rect()).split(",").map(Number);
    return v.length === 4 && v[2] > v[0] ? v : null;
  }
  const inRect = (r, p) => r !== null && p[0] >= r[0] && p[0] < r[2] && p[1] >= r[1] && p[1] < r[3];
  // ImGui's buttons: 0 left, 1 right, 2 middle; the DOM's: 0 left, 1 middle, 2 right.
  const imguiButton = (b) => (b === 1 ? 2 : b === 2 ? 1 : b);
  const stop = (e) => { e.stopImmediatePropagation(); };

  // --- Mouse and wheel: before emscripten's GLFW (its listeners are the canvas's, capturing;
  // these are the window's, capturing, so they run first and stop the event there).
  let buttonsDown = 0;
  window.addEventListener("mousemove", (e) => {
    if (e.target !== canvas && buttonsDown === 0) return;
    stop(e);
    const p = place(e.clientX, e.clientY);
    send(MOVE, p[0], p[1]);
  }, true);
  window.addEventListener("mousedown", (e) => {
    if (e.target !== canvas) return;
    stop(e);
    const p = place(e.clientX, e.clientY);
    send(MOVE, p[0], p[1]);
    send(PRESS, imguiButton(e.button), 0);
    buttonsDown |= 1 << e.button;
    canvas.focus();
  }, true);
  window.addEventListener("mouseup", (e) => {
    if (e.target !== canvas && (buttonsDown & (1 << e.button)) === 0) return;
    stop(e);
    const p = place(e.clientX, e.clientY);
    send(MOVE, p[0], p[1]);
    send(RELEASE, imguiButton(e.button), 0);
    buttonsDown &= ~(1 << e.button);
  }, true);
  canvas.addEventListener("mouseleave", () => { if (buttonsDown === 0) send(LEAVE, 0, 0); });
  window.addEventListener("wheel", (e) => {
    if (e.target !== canvas) return;
    stop(e);
    e.preventDefault();
    const perNotch = e.deltaMode === 1 ? 3 : e.deltaMode === 2 ? 1 / 8 : 100;  // lines, pages, pixels
    const p = place(e.clientX, e.clientY);
    send(MOVE, p[0], p[1]);
    send(WHEEL, -e.deltaX / perNotch, -e.deltaY / perNotch);
  }, { capture: true, passive: false });

  // --- The page's own buttons (#bar, bottom right): no panel is laid out under them.
  function reserve() {
    const bar = document.getElementById("bar");
    if (!bar || typeof Module === "undefined" || !Module.calledRun || !Module._shadestep_reserve_bottom) return;
    const r = canvas.getBoundingClientRect();
    Module._shadestep_reserve_bottom(Math.max(0, Math.ceil((r.bottom - bar.getBoundingClientRect().top + 2) * (canvas.height / r.height))));
    if (Module._shadestep_wake) Module._shadestep_wake();
  }
  window.addEventListener("resize", reserve);
  const waitForRun = setInterval(() => {
    if (typeof Module !== "undefined" && Module.calledRun) { clearInterval(waitForRun); reserve(); }
  }, 50);
  if (typeof ResizeObserver !== "undefined") {
    const bar = document.getElementById("bar");
    if (bar) new ResizeObserver(reserve).observe(bar);
  }

  // --- Touch.
  let gesture = null;  // {kind: "maybe-tap" | "drag" | "scroll" | "pinch" | "done", ...}
  function clearTimer() { if (gesture && gesture.timer) { clearTimeout(gesture.timer); gesture.timer = 0; } }
  function pinchOf(t) {
    const a = place(t[0].clientX, t[0].clientY), b = place(t[1].clientX, t[1].clientY);
    return { mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], dist: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])) };
  }
  // A finger's click: the place, the press, the release, then no pointer (a lifted finger
  // hovers nothing: no tooltip is left over what it tapped).
  function click(p) {
    send(MOVE, p[0], p[1]);
    send(PRESS, 0, 0);
    send(RELEASE, 0, 0);
    send(LEAVE, 0, 0);
  }
  window.addEventListener("touchstart", (e) => {
    if (e.target !== canvas) return;
    stop(e);
    e.preventDefault();
    canvas.focus();
    clearTimer();
    if (gesture && gesture.kind === "drag") send(RELEASE, 0, 0);
    if (e.touches.length >= 2) {
      const p = pinchOf(e.touches);
      gesture = { kind: "pinch", dist: p.dist };
      send(MOVE, p.mid[0], p.mid[1]);
      return;
    }
    const t = e.changedTouches[0];
    const p = place(t.clientX, t.clientY);
    gesture = { kind: "maybe-tap", id: t.identifier, start: p, last: p, overStage: inRect(stageRect(), p) };
    send(MOVE, p[0], p[1]);  // the finger's place now: a press, if any, comes later
    gesture.timer = setTimeout(() => {
      if (gesture && gesture.kind === "maybe-tap") {
        gesture.kind = "done";  // long-press: a click where the finger is
        click(gesture.last);
      }
    }, kLongPressMs);
  }, { capture: true, passive: false });
  window.addEventListener("touchmove", (e) => {
    if (!gesture) return;
    stop(e);
    e.preventDefault();
    if (gesture.kind === "pinch") {
      if (e.touches.length < 2) return;
      const p = pinchOf(e.touches);
      const notches = Math.log(p.dist / gesture.dist) / kPinchPerNotch;
      if (Math.abs(notches) >= 0.05) {
        send(MOVE, p.mid[0], p.mid[1]);
        send(WHEEL, 0, notches);
        gesture.dist = p.dist;
      }
      return;
    }
    let t = null;
    for (const c of e.changedTouches) if (c.identifier === gesture.id) t = c;
    if (t === null) return;
    const p = place(t.clientX, t.clientY);
    if (gesture.kind === "maybe-tap" && Math.hypot(p[0] - gesture.start[0], p[1] - gesture.start[1]) > kSlop) {
      clearTimer();
      gesture.kind = gesture.overStage ? "drag" : "scroll";
      if (gesture.kind === "drag") send(PRESS, 0, 0);  // at the start: the queue has the finger there
    }
    if (gesture.kind === "drag") {
      send(MOVE, p[0], p[1]);
    } else if (gesture.kind === "scroll") {
      // The content follows the finger: a finger moving up scrolls the panel down.
      send(WHEEL, (p[0] - gesture.last[0]) / kSwipePixelsPerNotch, (p[1] - gesture.last[1]) / kSwipePixelsPerNotch);
    }
    gesture.last = p;
  }, { capture: true, passive: false });
  function touchEnd(e) {
    if (!gesture) return;
    stop(e);
    e.preventDefault();
    if (gesture.kind === "pinch") {
      if (e.touches.length === 0) gesture = null;
      else gesture.kind = "done";
      return;
    }
    clearTimer();
    if (gesture.kind === "maybe-tap" && e.type === "touchend") click(gesture.last);
    if (gesture.kind === "drag") send(RELEASE, 0, 0);
    if (gesture.kind !== "done" && e.touches.length === 0) send(LEAVE, 0, 0);
    if (e.touches.length === 0) gesture = null;
    else gesture.kind = "done";
  }
  window.addEventListener("touchend", touchEnd, { capture: true, passive: false });
  window.addEventListener("touchcancel", touchEnd, { capture: true, passive: false });
})();
