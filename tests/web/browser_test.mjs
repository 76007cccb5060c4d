// The page in a real browser: Debian's chromium-headless-shell (SwiftShader WebGL2) driven
// through the DevTools protocol with puppeteer-core. Serves the site on a free localhost port,
// loads it, waits for the first frames, presses Right, Enter, E and P, clicks a pixel of the
// stage, and checks each effect through window.shadestep (index.html); the clicked pixel's
// colour in a screenshot equals the core's rgba8; a broken scene from the file picker shows the
// reader's one line and changes nothing; the console shows no error. The Compare tab (2) shows
// the WebGL2 reference, labelled with the browser's renderer, with difference statistics within
// the measured tolerances (below), and the core against the reference for the deck's triangle and
// 40x40 Gaussian in every method stays within them; a broken lesson opened through the page's
// file picker (the browser's file chooser) shows its one-line message and changes nothing; the
// PNG download (F12) holds the pixels of the view.
//   node browser_test.mjs SITE_DIR [OUT_DIR]     (OUT_DIR: screenshots, default SITE_DIR/../browser-test)
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import puppeteer from "puppeteer-core";
import { PNG } from "pngjs";
import { serve } from "./static_server.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(process.argv[2] || path.join(here, "../../build-web/site"));
const out = path.resolve(process.argv[3] || path.join(site, "../browser-test"));
const chromium = process.env.SHADESTEP_CHROMIUM || "/usr/bin/chromium-headless-shell";
const badScene = path.join(here, "../data/scenes/bad/trailing-comma.json");
const badLesson = path.join(here, "../data/bad_lessons/bad-method.json");
fs.mkdirSync(out, { recursive: true });

let failures = 0;
function check(ok, what, detail = "") {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}${detail ? ": " + detail : ""}`);
  if (!ok) failures++;
  return ok;
}

// --- The site on a static server (static_server.mjs) ---
const { server, url } = await serve(site);

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: "shell",
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--lang=pt-BR"],
});
const errors = [];
try {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  // The browser's language: Brazilian Portuguese (the page follows navigator.language).
  await page.evaluateOnNewDocument(() => {
    Object.defineProperty(navigator, "language", { get: () => "pt-BR" });
    Object.defineProperty(navigator, "languages", { get: () => ["pt-BR", "pt"] });
  });
  await page.setViewport({ width: 1280, height: 720 });
  const t0 = Date.now();
  await page.goto(url, { waitUntil: "load" });
  const state = () => page.evaluate(() => window.shadestep.state());
  const ready = () => page.waitForFunction(() => {
    try { const s = window.shadestep.state(); return s.frames > 3 && !s.busy; } catch (e) { return false; }
  }, { timeout: 60000, polling: 50 });
  const until = (f, arg) => page.waitForFunction(f, { timeout: 15000, polling: 50 }, arg).then(() => true, () => false);
  await ready();
  let s = await state();
  console.log(`first frame ${s.first_frame_ms.toFixed(0)} ms after navigation; ready after ${Date.now() - t0} ms`);

  // Not blank: the canvas shows the lesson (many colours), not one flat colour.
  const colours = (png) => {
    const set = new Set();
    for (let i = 0; i < png.data.length; i += 4 * 97) set.add(png.data.readUInt32BE(i));
    return set.size;
  };
  let png = PNG.sync.read(await page.screenshot({ type: "png" }));
  check(colours(png) > 30, "the page is not blank", `${colours(png)} colours sampled`);
  check(s.lesson === "01-illumination.json" && s.lesson_step === 0, "lesson 01 at its first step", `${s.lesson} step ${s.lesson_step}`);
  check(s.language === "pt", "language from the browser (pt-BR)", s.language);
  check(s.steps > 0, "a recording is shown", `${s.steps} steps`);

  // Right: the next pixel of the recording (from the polygon's step: past its first scanline's
  // step), Right again, Left back to the first one.
  const step0 = s.step;
  await page.keyboard.press("ArrowRight");
  const right1 = await until((k) => window.shadestep.state().step > k, step0);
  const step1 = (await state()).step;
  await page.keyboard.press("ArrowRight");
  const right2 = await until((k) => window.shadestep.state().step > k, step1);
  const step2 = (await state()).step;
  await page.keyboard.press("ArrowLeft");
  const left = await until((k) => window.shadestep.state().step === k, step1);
  check(right1 && right2 && left, "Right, Right, Left step through the pixels", `${step0} -> ${step1} -> ${step2} -> ${(await state()).step}`);

  // Enter, away from the lesson step's view: back to it first (the panel says "Enter returns").
  await page.keyboard.press("Enter");
  check(await until((k) => { const q = window.shadestep.state(); return q.step === k && q.lesson_step === 0; }, step0),
        "Enter after stepping away: back to the lesson step's view", `${(await state()).step} (lesson step ${(await state()).lesson_step})`);
  // Enter again: the lesson's next step.
  await page.keyboard.press("Enter");
  check(await until(() => window.shadestep.state().lesson_step === 1), "Enter: the lesson's next step", `${(await state()).lesson_step}`);
  await ready();

  // The whole of lesson 01 in Portuguese with the keyboard alone: Enter to its last step (its
  // exercises included), then Backspace back to step 2 for the checks below.
  {
    const total = (await state()).lesson_steps;
    const walked = [];
    let ok = total > 2;
    for (let k = 2; k < total && ok; ++k) {
      await page.keyboard.press("Enter");
      ok = await until((n) => window.shadestep.state().lesson_step === n, k);
      await ready();
      walked.push((await state()).lesson_step + 1);
    }
    const end = await state();
    check(ok && end.lesson_step === total - 1 && end.lesson === "01-illumination.json" && end.language === "pt",
          "Enter walks lesson 01 to its last step, in Portuguese", `steps ${walked.join(" ")} of ${total} (${end.lesson}, ${end.language})`);
    for (let k = end.lesson_step - 1; k >= 1 && ok; --k) {
      await page.keyboard.press("Backspace");
      ok = await until((n) => window.shadestep.state().lesson_step === n, k);
    }
    await ready();
    check(ok && (await state()).lesson_step === 1, "Backspace walks it back to step 2", `${(await state()).lesson_step}`);
  }

  // E: the language switches.
  await page.keyboard.press("KeyE");
  check(await until(() => window.shadestep.state().language === "en"), "E switches to English", (await state()).language);

  // P: presentation mode.
  await page.keyboard.press("KeyP");
  check(await until(() => window.shadestep.state().presentation === true), "P: presentation mode", String((await state()).presentation));
  await ready();
  await page.screenshot({ path: path.join(out, "page-1280x720.png") });

  // The full image (End) without overlays (O), then a click on a pixel of the stage.
  await page.keyboard.press("End");
  await page.keyboard.press("KeyO");
  await new Promise((r) => setTimeout(r, 500));
  await ready();
  s = await state();
  const [w, h] = s.image;
  const st = s.stage;
  const toScreen = (x, y) => [st.origin[0] + (x + 0.5) * st.scale, st.origin[1] - (y + 0.5) * st.scale];
  const visible = ([sx, sy]) => sx > st.min[0] + 4 && sx < st.max[0] - 4 && sy > st.min[1] + 4 && sy < st.max[1] - 4;
  // A lit pixel near the middle of what the stage shows (not the clear colour).
  const cx = Math.floor(((st.min[0] + st.max[0]) / 2 - st.origin[0]) / st.scale);
  const cy = Math.floor((st.origin[1] - (st.min[1] + st.max[1]) / 2) / st.scale);
  const clear = await page.evaluate(() => window.shadestep.coreRgba(0, 0));
  let pick = null;
  for (let r = 0; r < 40 && !pick; r++) {
    for (const [dx, dy] of [[r, 0], [-r, 0], [0, r], [0, -r], [r, r], [-r, -r]]) {
      const x = Math.min(w - 1, Math.max(0, cx + dx)), y = Math.min(h - 1, Math.max(0, cy + dy));
      const c = await page.evaluate((a, b) => window.shadestep.coreRgba(a, b), x, y);
      if (c && visible(toScreen(x, y)) && c.join() !== clear.join()) { pick = [x, y]; break; }
    }
  }
  // The layout may move a little when the mouse hovers the stage (the status line): aim again
  // with the transform of the frame under the mouse.
  const aim = async (p) => {
    let at = null;
    for (let k = 0; k < 3; k++) {
      const t = (await state()).stage;
      at = [t.origin[0] + (p[0] + 0.5) * t.scale, t.origin[1] - (p[1] + 0.5) * t.scale];
      await page.mouse.move(at[0], at[1]);
      await new Promise((r) => setTimeout(r, 200));
    }
    return at;
  };
  if (check(pick !== null, "a lit pixel is visible on the stage", JSON.stringify(st))) {
    await aim(pick);
    await page.mouse.down();
    await new Promise((r) => setTimeout(r, 120));  // held across frames (ImGui 1.86 has no input queue)
    await page.mouse.up();
    const clicked = await until((p) => { const q = window.shadestep.state().pixel; return q && q.x === p[0] && q.y === p[1]; }, pick);
    s = await state();
    check(clicked, "the click selects that pixel", `${JSON.stringify(pick)} -> ${JSON.stringify(s.pixel)}`);
    // Its colour on screen (inside its cell, off the grid lines and the sample dot) = the core's rgba8.
    await page.mouse.move(5, 5);
    await new Promise((r) => setTimeout(r, 300));
    const t = (await state()).stage;  // the transform of the frame being captured
    const [sx, sy] = [t.origin[0] + (pick[0] + 0.5) * t.scale, t.origin[1] - (pick[1] + 0.5) * t.scale];
    png = PNG.sync.read(await page.screenshot({ type: "png" }));
    const off = t.scale >= 8 ? t.scale * 0.3 : 0;
    const px = Math.floor(sx + off), py = Math.floor(sy + off);
    const i = (py * png.width + px) * 4;
    const onScreen = [png.data[i], png.data[i + 1], png.data[i + 2]];
    const core = await page.evaluate((a, b) => window.shadestep.coreRgba(a, b), pick[0], pick[1]);
    check(core && onScreen.join() === core.slice(0, 3).join(), "the screenshot's colour of that pixel is the core's rgba8",
          `screen ${onScreen} at (${px},${py}), core ${core}, state ${JSON.stringify(s.pixel && s.pixel.rgba)}`);
    check(s.pixel && s.pixel.rgba && s.pixel.rgba.join() === core.join(), "the test object reports the same rgba8");
  }

  // --- The Compare tab: the WebGL2 reference (issue 12, item 4) ---
  // The renderer's name as this browser gives it to any page (read here on a canvas of our own,
  // not through the page's code).
  const rendererName = await page.evaluate(() => {
    const gl = document.createElement("canvas").getContext("webgl2");
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    return String((info && gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) || gl.getParameter(gl.RENDERER));
  });
  await page.keyboard.press("KeyP");  // the desk layout for the Compare tab's screenshot
  check(await until(() => window.shadestep.state().presentation === false), "P again: the desk layout");
  await page.keyboard.press("Digit2");
  const compared = await until(() => { const q = window.shadestep.state(); return q.tab === "compare" && q.complete && q.reference.present; });
  s = await state();
  const ref = s.reference;
  check(compared, "2: the Compare tab shows the WebGL2 reference", JSON.stringify(ref));
  check(ref.label.endsWith("on WebGL2 " + rendererName), "its label names the browser's renderer", `${ref.label} / ${rendererName}`);
  check(/^gl-(flat|smooth) \(emulated fixed function\) on WebGL2 /.test(ref.label) || /^gl-(phong|phong-clamped|vertex-color) \(deck's GLSL in ES 3\.00\) on WebGL2 /.test(ref.label),
        "the label says which program drew it (fixed function: an emulation)", ref.label);
  // Tolerances from measurement in SwiftShader (app/web/README.md, Measured): on the deck's
  // triangle every method gave at most 1/255 and 1 pixel covered by only one of the two (54
  // compared); on the 40x40 Gaussian at most 0.16% of the compared pixels (flat; the others at
  // most 0.002%) differed by more than 1/255, the mean channel difference was at most 0.0126 and
  // at most 35 pixels were covered by one only (a few pixels where the two rasterizers pick
  // another triangle differ by up to 166/255). The bounds below are 2-3 times that; a wrong
  // matrix, light, provoking vertex or equation moves thousands of pixels by far more.
  const st0 = ref.stats;
  check(st0 && ref.diff_map && st0.compared > 40 && st0.max <= 1 && st0.coverage_mismatches <= 1 && st0.equal_fraction >= 0.7,
        "lesson 01: the core vs the reference within 1/255, at most 1 coverage mismatch, >= 70% equal", st0 && st0.summary);
  await new Promise((r) => setTimeout(r, 300));
  await page.screenshot({ path: path.join(out, "compare-1280x720.png") });
  const refStats = (scene, method, lighting) => page.evaluate((a, b, c) =>
    JSON.parse(Module.UTF8ToString(Module.ccall("shadestep_reference_stats", "number", ["string", "string", "string"], [a, b, c]))),
    `/lessons/scenes/${scene}.json`, method, lighting);
  for (const [method, lighting] of [["flat", "fixed-function"], ["gouraud", "fixed-function"], ["phong", "deck-shader"],
                                    ["phong", "deck-shader-clamped"], ["color", "fixed-function"]]) {
    const t = await refStats("deck-triangle", method, lighting);
    check(t.stats && t.stats.max <= 1 && t.stats.coverage_mismatches <= 1 && t.stats.compared > 40,
          `deck triangle, ${method} (${lighting}): within 1/255`, t.stats ? t.stats.summary : JSON.stringify(t));
    const g = await refStats("deck-gaussian-40", method, lighting);
    const share = g.stats ? g.stats.over_1 / g.stats.compared : 1;
    check(g.stats && g.stats.compared > 100000 && share <= 0.005 && g.stats.mean <= 0.025 && g.stats.coverage_mismatches <= 100,
          `Gaussian 40x40, ${method} (${lighting}): <= 0.5% of pixels over 1/255, mean <= 0.025, <= 100 coverage mismatches`,
          g.stats ? `${g.stats.summary}; ${(100 * share).toFixed(3)}% over 1/255, ${g.stats.over_8} over 8/255` : JSON.stringify(g));
  }
  await page.keyboard.press("Digit1");
  check(await until(() => window.shadestep.state().tab === "step"), "1: back to the Step tab");
  await ready();

  // --- A broken lesson through the page's file picker: its one line, nothing else changes ---
  {
    const before = await state();
    const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 15000 }), page.click("#bar label")]);
    await chooser.accept([badLesson]);
    const shown = await until(() => /bad-method\.json/.test(document.getElementById("status").textContent));
    const status = await page.evaluate(() => document.getElementById("status").textContent);
    await new Promise((r) => setTimeout(r, 300));
    const after = await state();
    const expected = '/user/bad-method.json:/steps/0/method: expected one of "flat", "gouraud", "phong", "color", got "toon"';
    check(shown && status === expected, "a broken lesson from the file chooser shows the reader's one line", status);
    const same = ["lesson", "lesson_step", "lesson_steps", "step", "steps", "language", "presentation", "tab"].filter((k) => after[k] !== before[k]);
    check(same.length === 0 && after.message === status, "and nothing else changes", same.length ? same.map((k) => `${k} ${before[k]} -> ${after[k]}`).join(", ") : "");
  }

  // --- The PNG download (F12) holds the view's pixels ---
  {
    const downloads = path.join(out, "downloads");
    fs.rmSync(downloads, { recursive: true, force: true });
    fs.mkdirSync(downloads, { recursive: true });
    const cdp = await browser.target().createCDPSession();
    await cdp.send("Browser.setDownloadBehavior", { behavior: "allow", downloadPath: downloads });
    await page.mouse.move(640, 5);
    await new Promise((r) => setTimeout(r, 500));
    await ready();
    const view = PNG.sync.read(await page.screenshot({ type: "png" }));
    await page.keyboard.press("F12");
    let file = null;
    for (let k = 0; k < 100 && !file; k++) {
      await new Promise((r) => setTimeout(r, 100));
      file = fs.readdirSync(downloads).find((f) => /^shadestep-.*\.png$/.test(f)) || null;
    }
    if (check(file !== null, "F12 downloads a PNG", file || "nothing in " + downloads)) {
      await new Promise((r) => setTimeout(r, 200));  // written whole
      const shot = PNG.sync.read(fs.readFileSync(path.join(downloads, file)));
      // The page's HTML bar (status, Open, PNG) lies over the canvas in the screenshot, not in the view.
      const bar = await page.evaluate(() => { const r = document.getElementById("bar").getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; });
      let differ = 0, total = 0, first = "";
      if (shot.width === view.width && shot.height === view.height) {
        for (let y = 0; y < view.height; y++) {
          for (let x = 0; x < view.width; x++) {
            if (x >= bar[0] - 2 && x <= bar[2] + 2 && y >= bar[1] - 2 && y <= bar[3] + 2) continue;
            const i = (y * view.width + x) * 4;
            total++;
            if (shot.data[i] !== view.data[i] || shot.data[i + 1] !== view.data[i + 1] || shot.data[i + 2] !== view.data[i + 2]) {
              if (!differ) first = `(${x},${y}) png ${[shot.data[i], shot.data[i + 1], shot.data[i + 2]]} screen ${[view.data[i], view.data[i + 1], view.data[i + 2]]}`;
              differ++;
            }
          }
        }
      }
      check(shot.width === view.width && shot.height === view.height && total > 0 && differ === 0,
            "the PNG's pixels are the view's (the screenshot outside the HTML bar)",
            `${shot.width}x${shot.height} vs ${view.width}x${view.height}, ${differ} of ${total} differ ${first}`);
    }
  }

  // A broken scene from the file picker: the reader's one line, nothing else changes.
  const before = await state();
  const input = await page.$("#file");
  await input.uploadFile(badScene);
  const shown = await until(() => /trailing-comma\.json/.test(document.getElementById("status").textContent));
  const status = await page.evaluate(() => document.getElementById("status").textContent);
  const after = await state();
  check(shown && status.startsWith("/user/trailing-comma.json:") && !status.includes("\n"),
        "a broken scene shows the reader's one-line message", status);
  check(after.lesson === before.lesson && after.lesson_step === before.lesson_step && after.steps === before.steps,
        "and nothing else changes", `${after.lesson} ${after.lesson_step} ${after.steps}`);
  const frames = after.frames;
  check(await until((f) => window.shadestep.state().frames > f + 5, frames), "the page keeps running after it");

  // The state in localStorage: a reload comes back to the same lesson step and language.
  await new Promise((r) => setTimeout(r, 800));
  await page.reload({ waitUntil: "load" });
  await ready();
  s = await state();
  check(s.lesson === before.lesson && s.lesson_step === before.lesson_step && s.language === "en",
        "a reload keeps lesson, step and language (localStorage)", `${s.lesson} ${s.lesson_step} ${s.language}`);
  console.log(`page CPU per frame (medians of the last frames): own work ${s.own_ms_median.toFixed(2)} ms, ` +
              `its WebGL draw ${s.frame_parts_ms_median.draw.toFixed(2)} ms, the whole frame ${s.frame_ms_median.toFixed(2)} ms`);

  await page.setViewport({ width: 1920, height: 1080 });
  await new Promise((r) => setTimeout(r, 800));
  await page.screenshot({ path: path.join(out, "page-1920x1080.png") });
  check(errors.length === 0, "no error in the console", errors.join(" | "));
} finally {
  await browser.close();
  server.close();
}
console.log(failures === 0 ? `browser test passed (screenshots in ${out})` : `${failures} check(s) FAILED`);
process.exit(failures === 0 ? 0 : 1);
