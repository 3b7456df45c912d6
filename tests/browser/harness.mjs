// Shared pieces of the browser tests: a synthetic study, a server on an ephemeral loopback
// port, Debian's chromium through playwright-core, and the export read back from the database.
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, existsSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createRequire } from "node:module";

export const [percept, sourceDir] = [process.env.PERCEPT_EXECUTABLE, process.env.PERCEPT_SOURCE_DIR];
const require = createRequire(join(sourceDir, "package.json"));
const { chromium } = require("playwright-core");

export function makeStudy(kind) {
  const dir = mkdtempSync(join(tmpdir(), `percept-browser-${kind}-`));
  execFileSync(join(sourceDir, "tests/unit/server/make_test_study.sh"), [join(dir, "study"), kind]);
  return dir;
}

export async function startServer(dir) {
  const portFile = join(dir, "port");
  const db = join(dir, "study.sqlite");
  const child = spawn(percept, ["serve", join(dir, "study"), "--db", db, "--port", "0", "--port-file", portFile], { stdio: ["ignore", "pipe", "inherit"] });
  let out = "";
  child.stdout.on("data", (d) => { out += d; });
  for (let i = 0; i < 200 && !existsSync(portFile); i++) await new Promise((r) => setTimeout(r, 50));
  if (!existsSync(portFile)) throw new Error("the server did not start");
  const port = Number(readFileSync(portFile, "utf8"));
  await new Promise((r) => setTimeout(r, 50));
  const secret = (out.match(/admin secret[^:]*: ([0-9a-f]+)/) || [])[1];
  return { child, port, db, secret, url: `http://127.0.0.1:${port}/`, stop: () => new Promise((r) => { child.on("exit", r); child.kill("SIGTERM"); }) };
}

export async function launch(dir) {
  return chromium.launchPersistentContext(join(dir, "profile"), {
    executablePath: "/usr/bin/chromium",
    headless: true,
    viewport: { width: 1600, height: 1000 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--autoplay-policy=no-user-gesture-required"],
  });
}

export function exportResponses(db, format = "json") {
  const text = execFileSync(percept, ["export", "--db", db, "--format", format], { encoding: "utf8" });
  return format === "json" ? text.trim().split("\n").filter(Boolean).map((l) => JSON.parse(l)) : text;
}

// A real drag: press on the item, move in steps (pointer events), release over the target.
export async function drag(page, from, to) {
  const a = await from.boundingBox(), b = await to.boundingBox();
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move(a.x + a.width / 2 + 10, a.y + a.height / 2 + 10, { steps: 3 });
  await page.mouse.move(b.x + b.width / 2, b.y + Math.min(b.height / 2, 40), { steps: 8 });
  await page.mouse.up();
}

export function cleanup(dir) { rmSync(dir, { recursive: true, force: true }); }

export function check(condition, message) { if (!condition) throw new Error(message); }
