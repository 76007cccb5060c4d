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
import { check, failed } from "./checks.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(process.argv[2] || path.join(here, "../../build-web/site"));
const out = path.resolve(process.argv[3] || path.join(site, "../browser-test"));
const chromium = process.env.SHADESTEP_CHROMIUM || "/usr/bin/chromium-headless-shell";
const badScene = path.join(here, "../data/scenes/bad/trailing-comma.json");
const badLesson = path.join(here, "../data/bad_lessons/bad-method.json");
const ownScene = path.join(here, "../data/scenes/good/minimal.json");
fs.mkdirSync(out, { recursive: true });


// --- Links to a place, the text outside the canvas, idle ---
const lesson06 = JSON.parse(fs.readFileSync(path.join(here, "../../lessons/06-gouraud-scanline.json"), "utf8"));

// Every name and value of Chromium's accessibility tree, as a screen reader gets them.
async function axTexts(page) {
  const cdp = await page.target().createCDPSession();
  await cdp.send("Accessibility.enable");
  const { nodes } = await cdp.send("Accessibility.getFullAXTree");
  await cdp.detach();
  return nodes.filter((n) => !n.ignored).map((n) => ({ role: n.role && n.role.value, name: (n.name && n.name.value) || "" }));
}

// A lesson whose texts hold markup: one step of lesson 01 with its scene inline.
function evilLesson() {
  const l = JSON.parse(fs.readFileSync(path.join(here, "../../lessons/01-illumination.json"), "utf8"));
  l.scene = JSON.parse(fs.readFileSync(path.join(here, "../../lessons", l.scene), "utf8"));
  const img = "<img src=x onerror=\"window.__pwned='lesson img'\">";
  const script = "<script>window.__pwned='lesson script'</script>";
  l.title = { pt: "Lição " + img, en: "Lesson " + img };
  l.steps = [{ ...l.steps[0], title: { pt: script, en: script }, text: { pt: img + " " + script, en: img + " " + script } }];
  delete l.steps[0].exercise;
  const file = path.join(out, "evil.json");
  fs.writeFileSync(file, JSON.stringify(l));
  return file;
}

async function links(page, state, ready, until) {
  const base = url;
  const open = async (query) => {
    await page.goto(base + query, { waitUntil: "load" });
    await ready();
    await until(() => !window.shadestep.state().place_pending);
    await ready();
    return state();
  };
  const htmlLang = () => page.evaluate(() => document.documentElement.lang);
  const statusText = () => page.evaluate(() => document.getElementById("status").textContent);

  // 1. The link: lesson 06 step 3, Portuguese, the Compare tab, pixel (8, 4).
  let s = await open("?lesson=06&step=3&lang=pt&tab=compare&pixel=8,4");
  check(s.lesson === "06-gouraud-scanline.json" && s.lesson_step === 2 && s.language === "pt" && s.tab === "compare" &&
        s.pixel && s.pixel.x === 8 && s.pixel.y === 4 && s.message === "",
        "link 1 (?lesson=06&step=3&lang=pt&tab=compare&pixel=8,4) lands there",
        `${s.lesson} step ${s.lesson_step + 1} ${s.language} ${s.tab} pixel ${JSON.stringify(s.pixel)} "${s.message}"`);
  const search = await page.evaluate(() => location.search);
  check(search === "?lesson=06&step=3&lang=pt&tab=compare&pixel=8,4" && s.address === search.slice(1),
        "the address stays that place (history.replaceState)", search);
  check(await htmlLang() === "pt-BR", "<html lang> is pt-BR", await htmlLang());
  // Moving changes the address without a reload: Tab to the Step tab is '1'.
  const navigations = await page.evaluate(() => performance.getEntriesByType("navigation").length);
  await page.keyboard.press("Digit1");
  check(await until(() => /tab=step/.test(location.search)), "the address follows the view (tab=step after 1)",
        await page.evaluate(() => location.search));
  check(await page.evaluate(() => performance.getEntriesByType("navigation").length) === navigations, "without a reload");

  // Ask before tell: at the open exercise's pixel the mirror hides what the step asks, as the
  // inspector does.
  s = await state();
  check(s.mirror && /Pixel p \(8, 4\)/.test(s.mirror.pixel) && /Ip = \?/.test(s.mirror.pixel) && !/\{/.test(s.mirror.text),
        "at the exercise's pixel (8, 4) the mirror hides Ip (ask before tell)", s.mirror && s.mirror.pixel);
  // The text outside the canvas, read from the accessibility tree: the step's title, Ip's value at
  // the next pixel (the core's colour there within the 4 decimals printed), the canvas's role and name.
  await page.keyboard.press("ArrowRight");
  await until(() => { const m = window.shadestep.state().mirror; return m && /Ip = \(/.test(m.pixel); });
  s = await state();
  const ax = await axTexts(page);
  const title = lesson06.steps[2].title.pt;
  check(ax.some((n) => n.name.includes(title)), "the accessibility tree holds the step's title", title);
  const ipNode = ax.find((n) => /Ip = \(/.test(n.name));
  if (check(ipNode !== undefined, "the accessibility tree holds Ip's value", ipNode ? ipNode.name : JSON.stringify(s.mirror))) {
    const at = ipNode.name.match(/Pixel p \((\d+), (\d+)\)/);
    const ip = ipNode.name.match(/Ip = \(([-\d,]+); ([-\d,]+); ([-\d,]+)\)/);
    const core = at && await page.evaluate((a, b) => window.shadestep.coreRgba(a, b), Number(at[1]), Number(at[2]));
    const values = ip ? ip.slice(1, 4).map((v) => Number(v.replace(",", "."))) : [];
    check(core && ip && values.every((v, i) => Math.abs(Math.round(v * 255) - core[i]) <= 1),
          "Ip's value there is the core's colour at that pixel (decimal comma)", `${ip && ip[0]} vs core ${core} at ${at && at[0]}`);
  }
  check(ax.some((n) => n.role === "application" && n.name.startsWith("shadestep:")), "the canvas has a role and a name",
        JSON.stringify(ax.find((n) => n.role === "application")));
  check(ax.some((n) => n.role === "button" && n.name === "Copiar link") && ax.some((n) => n.role === "button" && n.name.startsWith("Abrir")),
        "the page's buttons in the tree, in Portuguese");

  // Tab leaves the canvas for the page's buttons and comes back.
  await page.focus("#canvas");
  await page.keyboard.down("Shift");
  await page.keyboard.press("Tab");
  const first = await page.evaluate(() => document.activeElement.id);
  await page.keyboard.press("Tab");
  await page.keyboard.press("Tab");
  const third = await page.evaluate(() => document.activeElement.id);
  await page.keyboard.press("Tab");
  const back = await page.evaluate(() => document.activeElement.id);
  await page.keyboard.press("Tab");
  const last = await page.evaluate(() => document.activeElement.id);
  await page.keyboard.up("Shift");
  await page.keyboard.press("Tab");
  const again = await page.evaluate(() => document.activeElement.id);
  check(first === "png" && third === "open" && back === "canvas" && last === "png" && again === "canvas",
        "Shift+Tab leaves the canvas for the page's buttons (PNG, Copy link, Open) and back to it; Tab after the last returns",
        [first, third, back, last, again].join(" "));

  // The Open button's key: Ctrl+O on the canvas opens the file chooser (and does nothing else).
  {
    const before = await state();
    await page.focus("#canvas");
    const chooser = await Promise.all([page.waitForFileChooser({ timeout: 5000 }),
                                       page.keyboard.down("Control").then(() => page.keyboard.press("KeyO")).then(() => page.keyboard.up("Control"))])
      .then(([c]) => c, () => null);
    if (chooser) await chooser.cancel();
    await new Promise((r) => setTimeout(r, 300));
    const after = await state();
    check(chooser !== null && after.lesson_step === before.lesson_step && after.tab === before.tab, "Ctrl+O opens the file chooser",
          chooser ? "" : "no chooser");
  }

  // Copy link: the address on the clipboard; a classmate (a fresh context, no saved state) lands there.
  await browser.defaultBrowserContext().overridePermissions(new URL(base).origin, ["clipboard-read", "clipboard-write", "clipboard-sanitized-write"]);
  const href = await page.evaluate(() => location.href);
  await page.click("#copy-link");
  check(await until((h) => document.getElementById("status").textContent === "link copiado: " + h, href),
        "Copiar link: the status says the address was copied", await statusText());
  const clip = await page.evaluate(() => navigator.clipboard.readText().catch((e) => "unreadable: " + e));
  check(clip === href, "the clipboard holds the address", clip);
  {
    const context = await browser.createBrowserContext();
    const friend = await context.newPage();
    await friend.setViewport({ width: 1280, height: 720 });
    await friend.goto(clip, { waitUntil: "load" });
    await friend.waitForFunction(() => { try { const q = window.shadestep.state(); return q.frames > 3 && !q.busy && !q.place_pending; } catch (e) { return false; } },
                                 { timeout: 60000, polling: 50 });
    const f = await friend.evaluate(() => window.shadestep.state());
    check(f.lesson === "06-gouraud-scanline.json" && f.lesson_step === 2 && f.language === "pt" && f.tab === "step",
          "the copied link opens lesson 06 step 3 in Portuguese for a classmate", `${f.lesson} ${f.lesson_step + 1} ${f.language} ${f.tab}`);
    await context.close();
  }

  // E: the language switch changes <html lang> and the buttons.
  await page.focus("#canvas");
  await page.keyboard.press("KeyE");
  check(await until(() => document.documentElement.lang === "en" && document.getElementById("copy-link").textContent === "Copy link" &&
                          /lang=en/.test(location.search)), "E: <html lang> en, the buttons and the address in English",
        `${await htmlLang()} ${await page.evaluate(() => document.getElementById("copy-link").textContent)}`);

  // 2. Lesson 09 step 2 in English, no tab: the Step tab.
  s = await open("?lesson=09-phong&step=2&lang=en");
  check(s.lesson === "09-phong.json" && s.lesson_step === 1 && s.language === "en" && s.tab === "step" && s.message === "",
        "link 2 (?lesson=09-phong&step=2&lang=en) lands there", `${s.lesson} step ${s.lesson_step + 1} ${s.language} ${s.tab} "${s.message}"`);
  check(await htmlLang() === "en", "<html lang> is en", await htmlLang());

  // 3. Every value bad: the nearest place (the current lesson 09, step 1, the Step tab, the image's
  // corner pixel) and one line that names each, never a blank page.
  s = await open("?lesson=99&step=abc&lang=xx&tab=nope&pixel=99999,99999");
  const line = await statusText();
  check(s.lesson === "09-phong.json" && s.lesson_step === 0 && s.language === "en" && s.tab === "step" && s.pixel &&
        s.pixel.x === s.image[0] - 1 && s.pixel.y === s.image[1] - 1,
        "link 3 (every value bad) opens the nearest valid place", `${s.lesson} step ${s.lesson_step + 1} ${s.tab} ${JSON.stringify(s.pixel)}`);
  check(line === s.message && !line.includes("\n") && ["xx", "\"99\"", "abc", "nope", "99999"].every((w) => line.includes(w)),
        "with one line naming each bad value", line);
  const colours = await page.evaluate(() => window.shadestep.state().steps);
  check(colours > 0 && s.frames > 3, "and the page shows the lesson", `${colours} steps`);

  // Markup in an address and in a lesson's texts runs nothing and is shown as text.
  await page.evaluate(() => { delete window.__pwned; });
  const img = "<img src=x onerror=\"window.__pwned='address'\">";
  s = await open("?lesson=" + encodeURIComponent(img) + "&tab=" + encodeURIComponent("<script>window.__pwned='tab'</script>"));
  const injected = await page.evaluate(() => ({ pwned: window.__pwned, status: document.getElementById("status").textContent,
                                                 imgs: document.querySelectorAll("img, #bar script, #mirror script").length }));
  check(injected.pwned === undefined && injected.imgs === 0 && injected.status.includes("<img src=x onerror=") &&
        injected.status.includes("<script>"), "markup in the address runs nothing; the status holds it as text", JSON.stringify(injected));
  await (await page.$("#file")).uploadFile(evilLesson());
  check(await until(() => window.shadestep.state().lesson === "evil.json"), "a lesson with markup in its texts opens", (await state()).message);
  await until(() => /<script>/.test(document.getElementById("mirror-title").textContent));
  await new Promise((r) => setTimeout(r, 500));
  const mirror = await page.evaluate(() => ({ pwned: window.__pwned, title: document.getElementById("mirror-title").textContent,
                                               text: document.getElementById("mirror-text").textContent,
                                               elements: document.querySelectorAll("#mirror *").length, imgs: document.querySelectorAll("img").length }));
  check(mirror.pwned === undefined && mirror.imgs === 0 && mirror.elements === 4 && mirror.title.includes("<img src=x onerror=") &&
        mirror.title.includes("<script>") && mirror.text.includes("<script>window.__pwned='lesson script'</script>"),
        "its markup runs nothing; the mirror holds the characters as text", JSON.stringify(mirror));

  // Idle: no input, no render, nothing playing: at most one frame a second.
  await page.mouse.move(5, 5);
  await ready();
  await new Promise((r) => setTimeout(r, 1500));
  const f0 = (await state()).frames;
  await new Promise((r) => setTimeout(r, 4000));
  const f1 = (await state()).frames;
  check(f1 - f0 <= 5, "idle: at most one frame a second", `${f1 - f0} frames in 4 s`);
  await page.keyboard.press("ArrowRight");
  check(await until((f) => window.shadestep.state().frames > f, f1), "a key wakes it");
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

  // --- The Compare tab: the WebGL2 reference ---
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
    const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 15000 }), page.click("#open")]);
    await chooser.accept([badLesson]);
    const shown = await until(() => /bad-method\.json/.test(document.getElementById("status").textContent));
    const status = await page.evaluate(() => document.getElementById("status").textContent);
    await new Promise((r) => setTimeout(r, 300));
    const after = await state();
    // In the page's language (English here, after E), by the file's own name: no /user/ folder.
    const expected = 'bad-method.json:/steps/0/method: expected one of "flat", "gouraud", "phong", "color", got "toon"';
    check(shown && status === expected, "a broken lesson from the file chooser shows the reader's one line, by its name", status);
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
    // S: the state file as a download, the window's JSON (the lesson and its step).
    const now = await state();
    await page.keyboard.press("KeyS");
    let saved = null;
    for (let k = 0; k < 100 && !saved; k++) {
      await new Promise((r) => setTimeout(r, 100));
      saved = fs.readdirSync(downloads).find((f) => f === "shadestep-state.json") || null;
    }
    if (check(saved !== null, "S downloads the state file", saved || "nothing in " + downloads)) {
      await new Promise((r) => setTimeout(r, 200));
      const j = JSON.parse(fs.readFileSync(path.join(downloads, saved), "utf8"));
      check(String(j.lesson).endsWith(now.lesson) && j.lesson_step === now.lesson_step && j.lang === now.language,
            "its lesson, step and language are the page's", `${j.lesson} ${j.lesson_step} ${j.lang}`);
    }
  }

  // A broken scene from the file picker: the reader's one line, nothing else changes.
  const before = await state();
  const input = await page.$("#file");
  await input.uploadFile(badScene);
  const shown = await until(() => /trailing-comma\.json/.test(document.getElementById("status").textContent));
  const status = await page.evaluate(() => document.getElementById("status").textContent);
  const after = await state();
  check(shown && status === "trailing-comma.json:4:1: invalid JSON: syntax error while parsing object key - unexpected '}'; expected string literal",
        "a broken scene shows the reader's one-line message, by its name (no /user/)", status);
  check(after.lesson === before.lesson && after.lesson_step === before.lesson_step && after.steps === before.steps,
        "and nothing else changes", `${after.lesson} ${after.lesson_step} ${after.steps}`);
  // Idle, the page draws when something happens: a mouse move brings frames.
  const frames = (await state()).frames;
  await page.mouse.move(300, 300);
  await page.mouse.move(310, 305);
  check(await until((f) => window.shadestep.state().frames > f + 2, frames), "the page keeps running after it (a mouse move draws)");

  // A scene of one's own during the lesson sets the lesson aside: the status names it, the mirror
  // (the lesson panel's words) says so, and no placeholder reaches the text.
  await input.uploadFile(ownScene);
  const own = await until(() => document.getElementById("status").textContent === "opened: minimal.json" &&
                                /You opened your scene minimal\.json/.test(document.getElementById("mirror-text").textContent));
  const ownText = await page.evaluate(() => document.getElementById("status").textContent + " | " + document.getElementById("mirror-text").textContent);
  check(own && !/\{/.test(ownText), "a scene of one's own during a lesson: opened by its name, the lesson set aside, no placeholder", ownText);

  // The state in localStorage: a reload comes back to the same lesson step and language.
  await new Promise((r) => setTimeout(r, 800));
  await page.reload({ waitUntil: "load" });
  await ready();
  s = await state();
  check(s.lesson === before.lesson && s.lesson_step === before.lesson_step && s.language === "en",
        "a reload keeps lesson, step and language (localStorage)", `${s.lesson} ${s.lesson_step} ${s.language}`);
  console.log(`page CPU per frame (medians of the last frames): own work ${s.own_ms_median.toFixed(2)} ms, ` +
              `its WebGL draw ${s.frame_parts_ms_median.draw.toFixed(2)} ms, the whole frame ${s.frame_ms_median.toFixed(2)} ms`);

  await links(page, state, ready, until);
  await page.setViewport({ width: 1920, height: 1080 });
  await new Promise((r) => setTimeout(r, 800));
  await page.screenshot({ path: path.join(out, "page-1920x1080.png") });
  check(errors.length === 0, "no error in the console", errors.join(" | "));
} finally {
  await browser.close();
  server.close();
}
console.log(failed() === 0 ? `browser test passed (screenshots in ${out})` : `${failed()} check(s) FAILED`);
process.exit(failed() === 0 ? 0 : 1);
