// A screenshot of a build folder's report page, for the README.
//   node screenshot.js FOLDER OUT.png
"use strict";
const path = require("path");
const puppeteer = require("puppeteer-core");
(async function () {
  const [folder, out] = process.argv.slice(2);
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 1100 });
  await page.goto("file://" + path.resolve(folder, "index.html"), { waitUntil: "load" });
  await page.waitForFunction("window.geodomeReady === true", { timeout: 20000 });
  // A hub clicked, so the picture shows what a click tells.
  const hub = await page.evaluate(function () { return window.geodome.screen("hub", 40); });
  await page.mouse.click(hub.x, hub.y);
  await page.screenshot({ path: out });
  await browser.close();
})().catch(function (e) { console.error(e); process.exit(1); });
