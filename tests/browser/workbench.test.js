// The workbench in a real browser (Debian's chromium, headless, driven by
// playwright-core): open, change a gear ratio and see the top speed become
// the CLI's figure for the same file, switch modes, an invalid value shows
// the library's message, save and reload, the drive-cycle, DP and compare
// tabs, and the page without its chart library. Screenshots go to $OUT.
// Run by tests/browser/run.sh (which skips when chromium or node_modules
// are missing).
"use strict";
const assert = require("assert");
const { spawn, execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");

const NM = process.env.PT_WEB_NODE_MODULES;
const { chromium } = require(path.join(NM, "playwright-core"));
const OUT = process.env.OUT;
const CLI = process.env.PT_CLI;
const PY = process.env.PYTHON || "python3";
const SRC = process.env.PT_SOURCE_ROOT;
const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
const HEV = path.join(SRC, "examples/vehicles/paper000_hev.json");
fs.mkdirSync(OUT, { recursive: true });

let failures = 0;
const figures = [];
async function step(name, fn) {
  try { await fn(); console.log("ok   " + name); }
  catch (e) { failures++; console.log("FAIL " + name + "\n     " + (e.stack || e).toString().split("\n").slice(0, 8).join("\n     ")); }
}
function cli(args) { return execFileSync(CLI, args, { encoding: "utf8" }); }
// the tool's --json output: {"ok", "command", "input", "result", "warnings"}
function cliJson(args) { const out = JSON.parse(cli(args)); assert.strictEqual(out.ok, true, args.join(" ")); return out.result; }
function cliPerf(file) { return cliJson(["perf", file, "--json"]); }
function cliFails(args) {  // stderr of a refused command
  try { execFileSync(CLI, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] }); } catch (e) { return e.stderr; }
  throw new Error("the CLI accepted " + args.join(" "));
}
function topSpeed(report, mode) { return report.modes.find((m) => m.mode === mode).top_speed_kmh; }

function startServer(args) {
  return new Promise((resolve, reject) => {
    const p = spawn(PY, ["-m", "powertrain.web", "--port", "0", ...args], { stdio: ["ignore", "pipe", "pipe"] });
    let err = "";
    p.stderr.on("data", (d) => { err += d; });
    p.stdout.on("data", (d) => {
      const m = /http:\/\/([^/\s]+)\//.exec(String(d));
      if (m) resolve({ proc: p, url: "http://" + m[1] + "/", stderr: () => err });
    });
    p.on("exit", (code) => reject(new Error("server exited " + code + ": " + err)));
    setTimeout(() => reject(new Error("server did not start: " + err)), 15000);
  });
}

// body[data-seq] is the number of the last answered analysis (drawn or refused)
async function seq(page) { return Number(await page.evaluate(() => document.body.dataset.seq || 0)); }
async function ready(page, afterSeq) { await page.waitForFunction((s) => Number(document.body.dataset.seq || 0) > s, afterSeq); }
async function answered(page, action) { const before = await seq(page); await action(); await ready(page, before); }
async function value(page, sel) { return Number(await page.getAttribute(sel, "data-value")); }
async function setField(page, id, text) {
  await answered(page, async () => { await page.fill("#in-" + id, text); await page.press("#in-" + id, "Enter"); });
}
async function openBuiltin(page, name) {
  await answered(page, () => page.selectOption("#builtin", name));
  assert.strictEqual(await page.textContent("#docname"), name);
}
async function download(page, file) {
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#save")]);
  await dl.saveAs(file);
  return JSON.parse(fs.readFileSync(file, "utf8"));
}

(async () => {
  const srv = await startServer([HEV]);
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ["--no-sandbox"] });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.stack || e.message));
  // the whole page, and what a 1280x800 screen shows (docs/images are made from these)
  const shot = async (name) => {
    await page.screenshot({ path: path.join(OUT, name + ".png"), fullPage: true });
    await page.screenshot({ path: path.join(OUT, name + "-view.png") });
  };
  const base = cliPerf(HEV);

  await step("open: the hybrid window with the CLI's figures for the file", async () => {
    await page.goto(srv.url);
    await page.waitForSelector("body[data-state=ready]");
    assert.strictEqual(await page.textContent("#docname"), "paper000_hev.json");
    assert.ok(await page.isChecked("input[name=mode][value=hybrid]"));
    assert.strictEqual(await value(page, "#r-top-speed"), topSpeed(base, "hybrid"));
    const m = base.modes.find((x) => x.mode === "hybrid");
    assert.strictEqual(await value(page, "#r-max-grade"), m.max_grade_pct);
    assert.strictEqual(await value(page, "#r-accel"), m.accel_0_100_s);
    assert.strictEqual(await value(page, "#m-p1"), base.matching.p1_w / 1e3);
    assert.strictEqual(Number(await page.getAttribute("#checks", "data-failures")), base.failures);
    assert.strictEqual(await page.locator("#c-force .uplot").count(), 1, "the traction chart is drawn");
    await shot("workbench-open");
  });

  let edited;
  await step("change the 2nd gear ratio: the top speed becomes the CLI's for the saved file", async () => {
    const before = await value(page, "#r-top-speed");
    await setField(page, "ratios", "3.5, 1.6");
    const after = await value(page, "#r-top-speed");
    assert.notStrictEqual(after, before);
    edited = path.join(OUT, "edited.json");
    const doc = await download(page, edited);
    assert.deepStrictEqual(doc.gearbox.ratios, [3.5, 1.6]);
    assert.strictEqual(after, topSpeed(cliPerf(edited), "hybrid"));
    figures.push(`top speed ${before.toFixed(2)} -> ${after.toFixed(2)} km/h (CLI on the saved file: ${topSpeed(cliPerf(edited), "hybrid").toFixed(2)})`);
    figures.push(`edit to redraw: ${JSON.stringify(await page.evaluate(() => window.__lastUpdate))}`);
  });

  await step("every edit recomputes: 20 edits of the mass, timed in the page (heavier is slower to 100 km/h)", async () => {
    const times = [], accel = { 1490: new Set(), 1510: new Set() };
    for (let i = 0; i < 20; i++) {
      const m = i % 2 ? 1510 : 1490;
      await setField(page, "mass", String(m));
      times.push(await page.evaluate(() => window.__lastUpdate));
      accel[m].add(await value(page, "#r-accel"));
    }
    assert.strictEqual(accel[1490].size, 1, "the same input gives the same figure");
    assert.strictEqual(accel[1510].size, 1);
    assert.ok([...accel[1510]][0] > [...accel[1490]][0], "0-100 km/h takes longer with 20 kg more");
    await setField(page, "mass", "1500");
    const sorted = (k) => times.map((t) => t[k]).sort((a, b) => a - b);
    const line = ["server_ms", "request_ms", "draw_ms", "total_ms"].map((k) => `${k} median ${sorted(k)[10].toFixed(1)} (max ${sorted(k)[19].toFixed(1)})`);
    figures.push("20 edits of the mass: " + line.join(", "));
  });

  for (const mode of ["electric", "engine", "hybrid"]) {
    await step(`switch to the ${mode} mode: its window and the CLI's top speed`, async () => {
      await answered(page, () => page.check(`input[name=mode][value=${mode}]`));
      const head = await page.textContent("#results th");
      assert.strictEqual(head, mode + " mode");
      assert.strictEqual(await value(page, "#r-top-speed"), topSpeed(cliPerf(edited), mode));
      const idle = await page.$$eval("fieldset.idle", (l) => l.map((x) => x.dataset.group));
      const want = { electric: ["Engine"], engine: ["Motor", "Battery"], hybrid: [] };
      assert.deepStrictEqual(idle, want[mode], "the components that do not drive are marked");
      assert.ok(await page.isVisible("#in-motor_max"), "and stay editable");
      await shot("workbench-" + mode);
    });
  }

  await step("ignore adhesion (an idealisation, named): the CLI's --ignore-adhesion figures", async () => {
    const real = await value(page, "#r-accel");
    await answered(page, () => page.check("#ignore-adhesion"));
    const ideal = await value(page, "#r-accel");
    const cliIdeal = cliJson(["perf", edited, "--ignore-adhesion", "--json"]).modes.find((m) => m.mode === "hybrid");
    assert.strictEqual(ideal, cliIdeal.accel_0_100_s);
    assert.ok(ideal < real, `faster without the adhesion limit: ${ideal} < ${real}`);
    assert.match(await page.textContent("#results"), /adhesion ignored: idealised/);
    await answered(page, () => page.uncheck("#ignore-adhesion"));
    assert.strictEqual(await value(page, "#r-accel"), real);
  });

  await step("an invalid value is marked with the library's own message", async () => {
    await setField(page, "mass", "-5");
    const msg = (await page.textContent(".field.invalid .msg")).trim();
    assert.strictEqual(await page.getAttribute(".field.invalid", "data-field"), "mass");
    const bad = JSON.parse(fs.readFileSync(edited, "utf8"));
    bad.vehicle.mass_kg = -5;
    const badFile = path.join(OUT, "invalid.json");
    fs.writeFileSync(badFile, JSON.stringify(bad));
    const stderr = cliFails(["check", badFile]);
    assert.ok(stderr.includes(msg), `the CLI says ${JSON.stringify(stderr)}, the page ${JSON.stringify(msg)}`);
    assert.ok(await page.isVisible("#error"));
    await shot("workbench-invalid");
    await setField(page, "mass", "1500");
    assert.strictEqual(await page.locator(".field.invalid").count(), 0);
    await setField(page, "ratios", "1.5, 3.6");  // not decreasing: the message names the element
    assert.strictEqual(await page.getAttribute(".field.invalid", "data-field"), "ratios");
    assert.match(await page.textContent(".field.invalid .msg"), /^\/gearbox\/ratios\/1: .*decreasing/);
    await setField(page, "ratios", "3.5, abc");  // not a number: refused before the library sees it
    assert.match(await page.textContent(".field.invalid .msg"), /expected a number, got 'abc'/);
    await setField(page, "ratios", "3.5, 1.6");
    assert.strictEqual(await page.locator(".field.invalid").count(), 0);
    assert.ok(await page.isHidden("#error"));
  });

  await step("save and reload: the saved file opens with the same figures", async () => {
    const saved = path.join(OUT, "saved.json");
    const doc = await download(page, saved);
    assert.strictEqual(doc.vehicle.mass_kg, 1500);
    const want = await value(page, "#r-top-speed");
    await openBuiltin(page, "paper000_ev");
    await answered(page, () => page.setInputFiles("#file", saved));
    assert.strictEqual(await page.textContent("#docname"), "saved");
    assert.strictEqual(await page.inputValue("#in-ratios"), "3.5, 1.6");
    // the mode stays what it was (paper000_ev has only the electric one) where the file has it
    assert.ok(await page.isChecked("input[name=mode][value=electric]"));
    assert.strictEqual(await value(page, "#r-top-speed"), topSpeed(cliPerf(saved), "electric"));
    await answered(page, () => page.check("input[name=mode][value=hybrid]"));
    assert.strictEqual(await value(page, "#r-top-speed"), want);
    assert.strictEqual(want, topSpeed(cliPerf(saved), "hybrid"));
  });

  await step("drive cycle tab: backward WLTC fuel is the CLI's; forward run drawn", async () => {
    await page.click("#tab-cycle");
    await page.selectOption("#cycle-name", "WLTC_3b");
    await page.selectOption("#cycle-method", "backward");
    await page.click("#cycle-run");
    await page.waitForSelector("#cy-fuel");
    const cy = cliJson(["cycle", path.join(OUT, "saved.json"), "--cycle", "WLTC_3b", "--json"]);
    assert.strictEqual(await value(page, "#cy-fuel"), cy.fuel_g);
    assert.strictEqual(await page.locator("#c-map .uplot").count(), 1);
    await shot("workbench-cycle");
    await page.selectOption("#cycle-method", "forward");
    await page.click("#cycle-run");
    await page.waitForFunction(() => document.querySelector("#cycle-status").textContent.startsWith("forward"), null, { timeout: 60000 });
    await shot("workbench-cycle-forward");
  });

  await step("DP tab: the plug-in hybrid's SOC, DP against the rules, fuel saved", async () => {
    await page.click("#tab-perf");
    await openBuiltin(page, "paper001_tmed_phev");
    await page.click("#tab-dp");
    await page.click("#dp-run");
    await page.waitForSelector("#dp-saved", { timeout: 60000 });
    const saved = await value(page, "#dp-saved");
    assert.ok(Number.isFinite(saved) && saved >= 0, "DP uses no more fuel than the rules: saved " + saved);
    const soc0 = await value(page, "#dp-soc0");
    const dp = cliJson(["dp", "paper001_tmed_phev", "--cycle", "WLTC_3b", "--soc0", String(soc0), "--json"]);
    assert.strictEqual(await value(page, "#dp-fuel"), dp.fuel_g, "the DP's fuel is the CLI's from the same SOC");
    figures.push(`DP on WLTC (paper001_tmed_phev): ${await page.textContent("#dp-status")}, saved ${saved.toFixed(1)} g`);
    await shot("workbench-dp");
  });

  await step("DP tab: an infeasible problem shows the library's message", async () => {
    await page.click("#tab-perf");
    await openBuiltin(page, "paper000_ice");
    await page.click("#tab-dp");
    await page.click("#dp-run");
    await page.waitForFunction(() => document.querySelector("#dp-status").classList.contains("bad"));
    assert.match(await page.textContent("#dp-status"), /PT_E_UNSUPPORTED: .*no battery/);
  });

  await step("compare tab: two vehicles' figures, each the CLI's", async () => {
    await page.click("#tab-perf");
    await openBuiltin(page, "paper000_hev");
    await answered(page, () => page.check("input[name=mode][value=hybrid]"));
    await page.click("#tab-compare");
    await page.selectOption("#cmp-builtin", "paper000_ice");  // no hybrid mode: B shows its engine mode
    await page.waitForFunction(() => document.querySelector("#cmp-status").textContent.includes("paper000_ice"));
    const modes = await page.$$eval("#cmp-table tr:nth-child(2) td", (t) => t.map((c) => c.textContent));
    assert.deepStrictEqual(modes.slice(1), ["hybrid", "engine"]);
    const cells = await page.$$eval("#cmp-table tr:nth-child(3) td", (t) => t.map((c) => Number(c.dataset.value)));
    assert.strictEqual(cells[1], topSpeed(cliPerf(HEV), "hybrid"));
    assert.strictEqual(cells[2], topSpeed(cliJson(["perf", "paper000_ice", "--json"]), "engine"));
    assert.strictEqual(await page.locator("#c-cmpforce .uplot").count(), 1);
    await shot("workbench-compare");
  });

  await step("charts: hover shows values, a legend click hides a series, a drag zooms", async () => {
    await page.click("#tab-perf");
    const over = page.locator("#c-force .u-over");
    const box = await over.boundingBox();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    const shown = await page.$$eval("#c-force .u-legend .u-value", (v) => v.map((x) => x.textContent));
    assert.notStrictEqual(shown[0], "–", "the cursor's speed is shown: " + shown.join(" "));
    await page.click("#c-force .u-legend .u-series:nth-child(2) .u-label");
    assert.strictEqual(await page.locator("#c-force .u-legend .u-series:nth-child(2).u-off").count(), 1);
    await page.click("#c-force .u-legend .u-series:nth-child(2) .u-label");
    const before = await page.evaluate(() => { const u = window.__charts["c-force"].plot; return [u.scales.x.min, u.scales.x.max]; });
    await page.mouse.move(box.x + box.width * 0.2, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 5 });
    await page.mouse.up();
    const after = await page.evaluate(() => { const u = window.__charts["c-force"].plot; return [u.scales.x.min, u.scales.x.max]; });
    assert.ok(after[1] - after[0] < 0.5 * (before[1] - before[0]), `zoomed: ${before} -> ${after}`);
  });

  await step("keyboard: Tab reaches the inputs, typing and Enter recomputes", async () => {
    await page.click("#tab-perf");
    await page.focus("#in-mass");
    await page.keyboard.press("Tab");
    assert.strictEqual(await page.evaluate(() => document.activeElement.id), "in-cd");
    await answered(page, async () => {
      await page.keyboard.press("Control+A");
      await page.keyboard.type("0.35");
      await page.keyboard.press("Enter");
    });
    assert.strictEqual(await page.inputValue("#in-cd"), "0.35");
  });

  await step("no script errors in the page", async () => { assert.deepStrictEqual(errors, []); });
  await browser.close();
  srv.proc.kill();

  await step("without the chart library the page says so and still shows the figures", async () => {
    const bare = await startServer([HEV, "--node-modules", path.join(OUT, "no-such-folder")]);
    const b2 = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ["--no-sandbox"] });
    const p2 = await b2.newPage({ viewport: { width: 1280, height: 800 } });
    const errs = [];
    p2.on("pageerror", (e) => errs.push(e.message));
    await p2.goto(bare.url);
    await p2.waitForSelector("body[data-state=ready]");
    assert.ok(await p2.isVisible("#banner"));
    assert.match(await p2.textContent("#banner"), /chart library/);
    assert.strictEqual(Number(await p2.getAttribute("#r-top-speed", "data-value")), topSpeed(base, "hybrid"));
    assert.match(await p2.textContent("#c-force"), /chart library \(uPlot\) is missing/);
    assert.ok(bare.stderr().includes("no chart library"), "the server warned at start");
    assert.deepStrictEqual(errs, []);
    await p2.screenshot({ path: path.join(OUT, "workbench-nocharts.png") });
    await b2.close();
    bare.proc.kill();
  });

  for (const f of figures) console.log("figure: " + f);
  console.log(failures ? `${failures} step(s) failed` : "all steps passed");
  process.exit(failures ? 1 : 0);
})().catch((e) => { console.error(e); process.exit(1); });
