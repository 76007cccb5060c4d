// The page's pointer and touch in a real browser (chromium-headless-shell, touch emulated through
// the DevTools protocol): taps on named controls (found where the page drew their labels,
// shadestep_find_label) give exactly their effects, once each, on what is under the finger; a
// long-press on the stage picks that pixel; a swipe scrolls the lesson text; a pinch and one
// wheel notch zoom the stage by 10-25% a notch about the fingers' midpoint or the cursor; at
// 390x844 the one-column layout's tabs reach every pane and lesson 01 is followed to its end by
// taps alone; the page's own buttons cover nothing drawn (the strip under them is empty).
//   node touch_test.mjs SITE_DIR [OUT_DIR]     (OUT_DIR: screenshots, default SITE_DIR/../touch-test)
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import puppeteer from "puppeteer-core";
import { PNG } from "pngjs";
import { serve } from "./static_server.mjs";
import { check, failed, sleep } from "./checks.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(process.argv[2] || path.join(here, "../../build-web/site"));
const out = path.resolve(process.argv[3] || path.join(site, "../touch-test"));
const chromium = process.env.SHADESTEP_CHROMIUM || "/usr/bin/chromium-headless-shell";
fs.mkdirSync(out, { recursive: true });


// A fresh page (its own localStorage) at w x h with a touch screen, lesson 01 in Portuguese.
async function openPage(browser, url, w, h, mobile) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.evaluateOnNewDocument(() => {
    Object.defineProperty(navigator, "language", { get: () => "pt-BR" });
    Object.defineProperty(navigator, "languages", { get: () => ["pt-BR", "pt"] });
  });
  await page.setViewport({ width: w, height: h, hasTouch: true, isMobile: mobile, deviceScaleFactor: 1 });
  await page.goto(url, { waitUntil: "load" });
  const cdp = await page.target().createCDPSession();
  const p = {
    page, errors, cdp, context,
    state: () => page.evaluate(() => window.shadestep.state()),
    ready: () => page.waitForFunction(() => {
      try { const s = window.shadestep.state(); return s.frames > 3 && !s.busy; } catch (e) { return false; }
    }, { timeout: 60000, polling: 50 }),
    // A few frames drawn after what was sent (the queue hands a tap over three frames).
    settle: async () => {
      const f0 = (await p.state()).frames;
      await page.waitForFunction((f) => window.shadestep.state().frames >= f + 6, { timeout: 15000, polling: 30 }, f0).catch(() => {});
      await page.waitForFunction(() => !window.shadestep.state().busy, { timeout: 30000, polling: 50 }).catch(() => {});
    },
    // Where the page drew `label` (in the window whose name holds `win`), in CSS pixels; null if not drawn.
    find: (win, label) => page.evaluate((w, l) => {
      const at = Module.ccall("shadestep_find_label", "string", ["string", "string"], [w, l]);
      if (!at) return null;
      const [x, y] = at.split(",").map(Number);
      const r = Module.canvas.getBoundingClientRect();
      return [r.left + x * r.width / Module.canvas.width, r.top + y * r.height / Module.canvas.height];
    }, win, label),
    touch: (type, points) => cdp.send("Input.dispatchTouchEvent", {
      type, touchPoints: points.map(([x, y], id) => ({ x, y, id, radiusX: 4, radiusY: 4, force: 1 })),
    }),
  };
  p.tap = async (win, label) => {
    const at = await p.find(win, label);
    if (!at) return false;
    await page.touchscreen.tap(at[0], at[1]);
    await p.settle();
    return true;
  };
  p.longPress = async (x, y) => {
    await p.touch("touchStart", [[x, y]]);
    await sleep(900);
    await p.touch("touchEnd", []);
    await p.settle();
  };
  p.swipe = async (x, y, dx, dy, steps = 8) => {
    await p.touch("touchStart", [[x, y]]);
    for (let i = 1; i <= steps; ++i) {
      await p.touch("touchMove", [[x + dx * i / steps, y + dy * i / steps]]);
      await sleep(30);
    }
    await p.touch("touchEnd", []);
    await p.settle();
  };
  p.pinch = async (cx, cy, d0, d1, steps = 8) => {
    const at = (d) => [[cx - d / 2, cy], [cx + d / 2, cy]];
    await p.touch("touchStart", at(d0));
    for (let i = 1; i <= steps; ++i) {
      await p.touch("touchMove", at(d0 + (d1 - d0) * i / steps));
      await sleep(30);
    }
    await p.touch("touchEnd", []);
    await p.settle();
  };
  await p.ready();
  await p.settle();
  return p;
}

// The image point under a screen point, from the stage's transform in the page's state.
function imagePoint(s, x, y) {
  return [(x - s.stage.origin[0]) / s.stage.scale, (s.stage.origin[1] - y) / s.stage.scale];
}

// The page's own buttons (#bar) cover nothing drawn: with the bar hidden, the canvas under its
// box is one colour (the background of the empty strip the layout leaves there).
async function barCoversNothing(p, what) {
  const box = await p.page.evaluate(() => {
    const r = document.getElementById("bar").getBoundingClientRect();
    return [Math.floor(r.left), Math.floor(r.top), Math.ceil(r.right), Math.ceil(r.bottom)];
  });
  await p.page.evaluate(() => { document.getElementById("bar").style.visibility = "hidden"; });
  const png = PNG.sync.read(await p.page.screenshot({ type: "png" }));
  await p.page.evaluate(() => { document.getElementById("bar").style.visibility = ""; });
  const colours = new Set();
  for (let y = Math.max(0, box[1]); y < Math.min(png.height, box[3]); ++y)
    for (let x = Math.max(0, box[0]); x < Math.min(png.width, box[2]); ++x) colours.add(png.data.readUInt32BE((y * png.width + x) * 4));
  check(colours.size === 1, `${what}: nothing drawn under the page's Open / Copy link / PNG buttons`, `${colours.size} colours under ${JSON.stringify(box)}`);
}

const { server, url } = await serve(site);
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: "shell",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--lang=pt-BR"],
});
try {
  // --- 1. At a laptop's size with a touch screen: taps on the desk's named controls -------------
  {
    const p = await openPage(browser, url, 1366, 768, false);
    let s = await p.state(), t = null;
    check(s.lesson === "01-illumination.json" && s.language === "pt", "lesson 01 in Portuguese", `${s.lesson} ${s.language}`);
    // Lesson 01 step 1 is longer than the panel at 1366x768: a swipe up on its text scrolls it
    // (its "Passo >" moves up or out of view), a swipe down brings it back, and neither presses.
    const before = await p.find("Lesson", "Passo >");
    if (before) {
      s = await p.state();
      await p.swipe(before[0], 600, 0, -300);
      const moved = await p.find("Lesson", "Passo >");
      t = await p.state();
      check(moved === null || moved[1] < before[1] - 50, "a swipe up scrolls the lesson text", `"Passo >" at y ${before[1].toFixed(0)} -> ${moved ? moved[1].toFixed(0) : "out of view"}`);
      check(t.lesson_step === s.lesson_step && t.step === s.step, "a swipe presses nothing", `lesson step ${s.lesson_step} -> ${t.lesson_step}`);
      await p.swipe(before[0], 300, 0, 400);
      const back = await p.find("Lesson", "Passo >");
      check(back !== null && Math.abs(back[1] - before[1]) < 2, "a swipe down scrolls it back", back ? back[1].toFixed(0) : "not drawn");
    } else {
      check(false, "the lesson panel's labels are drawn");
    }
    // Four taps on the toolbar's "evento>": +1 each (emscripten's GLFW alone gave +1, +1, +2, +1).
    const steps = [s.step];
    for (let i = 0; i < 4; ++i) {
      check(await p.tap("shadestep", "evento>"), `"evento>" is drawn (tap ${i + 1})`);
      steps.push((await p.state()).step);
    }
    const deltas = steps.slice(1).map((v, i) => v - steps[i]);
    check(deltas.every((d) => d === 1), 'four taps on "evento>" step the recording once each', deltas.join(", "));
    // The lesson's "Passo >": the next lesson step, and nothing else (the recording steps to the
    // step's own place, the toolbar's buttons are not pressed).
    s = await p.state();
    check(await p.tap("Lesson", "Passo >"), 'the lesson\'s "Passo >" is drawn');
    t = await p.state();
    check(t.lesson_step === s.lesson_step + 1 && !t.presentation && t.tab === s.tab, 'a tap on "Passo >" is one lesson step', `${s.lesson_step} -> ${t.lesson_step}`);
    // "Apresentação (P)": presentation mode, and the lesson stays where it was.
    s = t;
    check(await p.tap("shadestep", "Apresentação (P)"), '"Apresentação (P)" is drawn');
    t = await p.state();
    check(t.presentation && t.lesson_step === s.lesson_step && t.step === s.step, 'a tap on "Apresentação" only switches to presentation',
          `presentation ${t.presentation}, lesson step ${s.lesson_step} -> ${t.lesson_step}, step ${s.step} -> ${t.step}`);
    await p.page.screenshot({ path: path.join(out, "touch-presentation-1366x768.png") });
    await barCoversNothing(p, "presentation at 1366x768");
    check(await p.tap("shadestep", "Modo mesa (P)"), '"Modo mesa (P)" is drawn');
    t = await p.state();
    check(!t.presentation && t.lesson_step === s.lesson_step, 'a tap on "Modo mesa" goes back to the desk', `presentation ${t.presentation}`);
    // The tabs' radio buttons.
    check(await p.tap("shadestep", "2 Comparação"), '"2 Comparação" is drawn');
    check((await p.state()).tab === "compare", 'a tap on "2 Comparação" opens Compare', (await p.state()).tab);
    check(await p.tap("shadestep", "1 Passo"), '"1 Passo" is drawn');
    check((await p.state()).tab === "step", 'a tap on "1 Passo" opens the stage', (await p.state()).tab);
    await barCoversNothing(p, "desk at 1366x768");

    // Long-press on a pixel of the stage: picked, as a click picks it.
    s = await p.state();
    const [x0, y0] = s.stage.min, [x1, y1] = s.stage.max;
    const sx = Math.round(x0 + (x1 - x0) * 0.5) + 0.5, sy = Math.round(y0 + (y1 - y0) * 0.5) + 0.5;
    const want = imagePoint(s, sx, sy).map(Math.floor);
    await p.longPress(sx, sy);
    t = await p.state();
    check(t.pixel !== null && t.pixel.x === want[0] && t.pixel.y === want[1],
          "a long-press on the stage picks the pixel under the finger", `${JSON.stringify(t.pixel)} (wanted ${want})`);

    // One wheel notch over the stage: 10-25% about the cursor.
    s = await p.state();
    const wx = x0 + (x1 - x0) * 0.3, wy = y0 + (y1 - y0) * 0.6;
    const under = imagePoint(s, wx, wy);
    await p.page.mouse.move(wx, wy);
    await p.page.mouse.wheel({ deltaY: -100 });
    await p.settle();
    t = await p.state();
    const ratio = t.stage.scale / s.stage.scale;
    const after = imagePoint(t, wx, wy);
    check(ratio >= 1.1 && ratio <= 1.25, "one wheel notch up zooms the stage in by 10-25%", `x${ratio.toFixed(3)} (${s.stage.scale.toFixed(2)} -> ${t.stage.scale.toFixed(2)} px per cell)`);
    check(Math.abs(after[0] - under[0]) * t.stage.scale <= 1.5 && Math.abs(after[1] - under[1]) * t.stage.scale <= 1.5,
          "... about the cursor", `image point ${under.map((v) => v.toFixed(2))} -> ${after.map((v) => v.toFixed(2))}`);
    s = t;
    await p.page.mouse.wheel({ deltaY: 100 });
    await p.settle();
    t = await p.state();
    check(Math.abs(t.stage.scale / s.stage.scale - 1 / ratio) < 0.01, "one notch down zooms back out", `x${(t.stage.scale / s.stage.scale).toFixed(3)}`);

    // A pinch on the stage: apart to twice the distance zooms in (about 1.2 a notch: x2 is about
    // 3.8 notches), about the fingers' midpoint.
    s = await p.state();
    const mid = [x0 + (x1 - x0) * 0.45, y0 + (y1 - y0) * 0.5];
    const atMid = imagePoint(s, mid[0], mid[1]);
    await p.pinch(mid[0], mid[1], 60, 120);
    t = await p.state();
    const pinchRatio = t.stage.scale / s.stage.scale;
    const afterMid = imagePoint(t, mid[0], mid[1]);
    check(pinchRatio > 1.6 && pinchRatio < 2.5, "a pinch apart (x2) zooms the stage in about as much", `x${pinchRatio.toFixed(3)}`);
    check(Math.abs(afterMid[0] - atMid[0]) * t.stage.scale <= 2 && Math.abs(afterMid[1] - atMid[1]) * t.stage.scale <= 2,
          "... about the fingers' midpoint", `${atMid.map((v) => v.toFixed(2))} -> ${afterMid.map((v) => v.toFixed(2))}`);
    check(t.step === s.step && JSON.stringify(t.pixel) === JSON.stringify(s.pixel), "a pinch clicks nothing", `step ${s.step} -> ${t.step}`);

    check(p.errors.length === 0, "no console error (1366x768)", p.errors.join(" | "));
    await p.context.close();
  }

  // --- 2. A phone, 390x844: one column with tabs; lesson 01 to its end by taps alone -----------
  {
    const p = await openPage(browser, url, 390, 844, true);
    await p.page.screenshot({ path: path.join(out, "touch-390x844-start.png") });
    const tabs = ["Rasterização", "Lição", "Inspetor", "Comparação", "Bandas de Mach", "Controles da cena"];
    for (const t of tabs) check((await p.find("Panes", t)) !== null, `the tab "${t}" is drawn at 390x844`);
    const wantTab = { "Comparação": "compare", "Bandas de Mach": "mach", "Rasterização": "step", "Inspetor": "step" };
    for (const t of ["Inspetor", "Comparação", "Bandas de Mach", "Controles da cena", "Rasterização"]) {
      check(await p.tap("Panes", t), `tap the tab "${t}"`);
      const s = await p.state();
      if (wantTab[t]) check(s.tab === wantTab[t], `the tab "${t}" shows its pane`, s.tab);
      await p.page.screenshot({ path: path.join(out, `touch-390x844-${t.replace(/ /g, "-")}.png`) });
      await barCoversNothing(p, `390x844, ${t}`);
    }
    check((await p.state()).stage.max[0] - (await p.state()).stage.min[0] > 300, "the stage takes the phone's width",
          `${((await p.state()).stage.max[0] - (await p.state()).stage.min[0]).toFixed(0)} px`);
    check(await p.tap("Panes", "Lição"), "tap the tab Lição");
    let s = await p.state();
    const n = s.lesson_steps;
    let ok = true;
    for (let k = 1; k < n && ok; ++k) {
      // "Passo >", swiped into view if the step's text pushed it below.
      for (let i = 0; i < 12 && !(await p.find("Lesson", "Passo >")); ++i) await p.swipe(195, 600, 0, -250);
      const before = (await p.state()).lesson_step;
      ok = check(await p.tap("Lesson", "Passo >"), `"Passo >" reached at lesson step ${before + 1}`);
      const after = (await p.state()).lesson_step;
      ok = check(after === before + 1, `one tap, one lesson step (${before + 1} -> ${after + 1} of ${n})`) && ok;
    }
    s = await p.state();
    check(s.lesson_step === n - 1, "lesson 01 followed to its last step by taps alone", `step ${s.lesson_step + 1} of ${n}`);
    await p.page.screenshot({ path: path.join(out, "touch-390x844-lesson-end.png") });
    await barCoversNothing(p, "390x844, the lesson's last step");
    check(p.errors.length === 0, "no console error (390x844)", p.errors.join(" | "));
    await p.context.close();
  }
} finally {
  await browser.close();
  server.close();
}
console.log(failed() === 0 ? "touch test: all passed" : `touch test: ${failed()} failed`);
process.exit(failed() === 0 ? 0 : 1);
