// A static server for the built site on a free localhost port (what any static web host does),
// shared by the browser test and the budget script: serve(siteDir) -> { server, url }. A file
// with a precompressed copy beside it (app.wasm.gz, written by the build) is sent as that copy
// with Content-Encoding: gzip when the browser accepts gzip; else as it is.
// As a program (scripts/run web): node static_server.mjs SITE_DIR [PORT]  (default 8000, 127.0.0.1).
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import { fileURLToPath } from "node:url";

const types = { ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".wasm": "application/wasm", ".data": "application/octet-stream",
                ".json": "application/json", ".png": "image/png" };

function handler(site) {
  return (req, res) => {
    const name = decodeURIComponent(new URL(req.url, "http://x").pathname);
    const file = path.join(site, name === "/" ? "index.html" : name);
    if (!file.startsWith(site) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      res.writeHead(404).end("not found");
      return;
    }
    const headers = { "Content-Type": types[path.extname(file)] || "application/octet-stream", "Vary": "Accept-Encoding" };
    const gz = file + ".gz";
    const gzip = /\bgzip\b/.test(req.headers["accept-encoding"] || "") && fs.existsSync(gz);
    if (gzip) headers["Content-Encoding"] = "gzip";
    headers["Content-Length"] = fs.statSync(gzip ? gz : file).size;
    res.writeHead(200, headers);
    if (req.method === "HEAD") res.end();
    else fs.createReadStream(gzip ? gz : file).pipe(res);
  };
}

export async function serve(site, port = 0) {
  const server = http.createServer(handler(path.resolve(site)));
  await new Promise((r) => server.listen(port, "127.0.0.1", r));
  return { server, url: `http://127.0.0.1:${server.address().port}/` };
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const { url } = await serve(process.argv[2] || ".", Number(process.argv[3] || 8000));
  console.log(`shadestep in the browser: ${url}  (gzip: the site's .gz files; Ctrl+C stops the server)`);
}
