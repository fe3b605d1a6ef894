#!/usr/bin/env node
// Peer frame generator for `fuzzymorph bench-quality`: morphs each pair of
// pairs.tsv with flubber 0.4.2 (https://github.com/veltman/flubber) and writes
// the frames as JSON, so the C++ benchmark can score them by the same metrics
// as fuzzymorph's own frames. Normally run through flubber_frames.sh, which
// installs flubber and sets NODE_PATH.
//
//   node flubber_frames.js PAIRS.tsv OUTPUT.json [--frames N] [--all]
//
// N (default 11, at least 2) frames are sampled at t = k/(N-1), k = 0..N-1.
// Pairs whose note starts with "LARGE" are skipped unless --all.
//
// Output:
//   {"peer": "flubber 0.4.2", "frames": N,
//    "pairs": [{"pair_id": "...", "seconds": S, "frames": [[[x, y], ...], ...]},
//              {"pair_id": "...", "error": "message"}, ...]}
// Each frame lists its points once (no closing repeat); all frames of a pair
// have the same number of points. "seconds" is the wall time of the
// flubber.interpolate() call plus the sampling of the N frames (reading and
// parsing the WKT files is not counted). A pair for which flubber throws gets
// "error" instead of "seconds" and "frames". The file is written to a
// temporary name and renamed at the end, so OUTPUT.json exists only when
// complete.
"use strict";

const fs = require("fs");
const path = require("path");
const flubber = require("flubber");

const PEER = "flubber 0.4.2";

// A bad command line or bad input: reported on one line, exit status 2.
class InputError extends Error {}

function fail(message) {
  throw new InputError(message);
}

function readText(file) {
  try {
    return fs.readFileSync(file, "utf8");
  } catch (error) {
    return fail(`cannot read ${file}: ${error.message}`);
  }
}

function parseArgs(argv) {
  const positional = [];
  let frames = 11;
  let all = false;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === "--all") {
      all = true;
    } else if (arg === "--frames") {
      const value = argv[++i];
      if (value === undefined || !/^[0-9]+$/.test(value) || Number(value) < 2) {
        fail(`--frames needs a whole number of at least 2, got '${value}'`);
      }
      frames = Number(value);
    } else if (arg.startsWith("--")) {
      fail(`unknown option '${arg}'`);
    } else {
      positional.push(arg);
    }
  }
  if (positional.length !== 2) {
    fail("usage: node flubber_frames.js PAIRS.tsv OUTPUT.json [--frames N] [--all]");
  }
  return { pairsFile: positional[0], output: positional[1], frames, all };
}

// pairs.tsv: tab separated, with a header line naming the columns.
function readPairs(pairsFile) {
  const lines = readText(pairsFile).split(/\r?\n/).filter((l) => l.trim() !== "");
  if (lines.length === 0) fail(`${pairsFile} is empty`);
  const header = lines[0].split("\t");
  const column = (name) => {
    const index = header.indexOf(name);
    if (index < 0) fail(`${pairsFile} has no column '${name}'`);
    return index;
  };
  const id = column("pair_id");
  const source = column("source_file");
  const target = column("target_file");
  const note = column("note");
  return lines.slice(1).map((line, i) => {
    const fields = line.split("\t");
    if (fields.length <= Math.max(id, source, target)) {
      fail(`${pairsFile}:${i + 2}: too few fields`);
    }
    return {
      pairId: fields[id],
      sourceFile: fields[source],
      targetFile: fields[target],
      note: fields[note] || "",
    };
  });
}

// The outer ring of a WKT POLYGON (its first ring) or of the first polygon of
// a MULTIPOLYGON, without the closing point. Z/M ordinates are ignored.
function readOuterRing(file) {
  const text = readText(file).trim().replace(/^SRID=\d+;/i, "");
  if (!/^(MULTI)?POLYGON\b/i.test(text)) {
    fail(`${file}: expected a WKT POLYGON or MULTIPOLYGON`);
  }
  // The first parenthesised group holding no parenthesis is the first ring of
  // the first polygon, for POLYGON and MULTIPOLYGON alike.
  const match = /\(([^()]*)\)/.exec(text);
  if (!match) fail(`${file}: no ring (empty geometry?)`);
  const ring = match[1].split(",").map((pointText) => {
    const ordinates = pointText.trim().split(/\s+/);
    const x = Number(ordinates[0]);
    const y = Number(ordinates[1]);
    if (ordinates.length < 2 || !Number.isFinite(x) || !Number.isFinite(y)) {
      fail(`${file}: bad point '${pointText.trim()}'`);
    }
    return [x, y];
  });
  if (ring.length > 1) {
    const first = ring[0];
    const last = ring[ring.length - 1];
    if (first[0] === last[0] && first[1] === last[1]) ring.pop();
  }
  if (ring.length < 3) fail(`${file}: the outer ring has fewer than 3 points`);
  return ring;
}

function signedArea(ring) {
  let twice = 0;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    twice += ring[j][0] * ring[i][1] - ring[i][0] * ring[j][1];
  }
  return twice / 2;
}

function counterClockwise(ring) {
  return signedArea(ring) > 0 ? ring : ring.slice().reverse();
}

function bboxDiagonal(ring) {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const [x, y] of ring) {
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return Math.hypot(maxX - minX, maxY - minY);
}

function morphPair(source, target, frameCount) {
  // flubber bisects every edge longer than maxSegmentLength before matching
  // the two rings. Its default of 10 assumes pixel units (SVG shapes a few
  // hundred pixels wide); our shapes come in glyph units (~1500 a letter),
  // degrees (a country spans ~10) and pixels, so a fixed 10 would bisect
  // glyphs into hundreds of points and leave countries untouched. We scale it
  // to the pair instead: the larger bounding-box diagonal of the two rings
  // divided by 100.
  const maxSegmentLength = Math.max(bboxDiagonal(source), bboxDiagonal(target)) / 100;
  const start = process.hrtime.bigint();
  const interpolator = flubber.interpolate(source, target, { string: false, maxSegmentLength });
  const frames = [];
  for (let k = 0; k < frameCount; k++) {
    const t = k === frameCount - 1 ? 1 : k / (frameCount - 1);
    frames.push(interpolator(t));
  }
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  return { seconds, frames };
}

function main() {
  const options = parseArgs(process.argv.slice(2));
  const pairsDir = path.dirname(path.resolve(options.pairsFile));
  const pairs = readPairs(options.pairsFile).filter((p) => options.all || !p.note.startsWith("LARGE"));

  // Written piece by piece: with --all a LARGE pair alone is tens of MB.
  const temporary = `${options.output}.tmp${process.pid}`;
  const fd = fs.openSync(temporary, "w");
  try {
    fs.writeSync(fd, `{"peer": ${JSON.stringify(PEER)}, "frames": ${options.frames}, "pairs": [`);
    pairs.forEach((pair, index) => {
      const source = counterClockwise(readOuterRing(path.join(pairsDir, pair.sourceFile)));
      const target = counterClockwise(readOuterRing(path.join(pairsDir, pair.targetFile)));
      let entry;
      try {
        const { seconds, frames } = morphPair(source, target, options.frames);
        entry = { pair_id: pair.pairId, seconds, frames };
      } catch (error) {
        const message = error && error.message ? error.message : String(error);
        process.stderr.write(`flubber_frames: ${pair.pairId}: flubber failed: ${message}\n`);
        entry = { pair_id: pair.pairId, error: message };
      }
      fs.writeSync(fd, (index === 0 ? "\n" : ",\n") + JSON.stringify(entry));
    });
    fs.writeSync(fd, "\n]}\n");
    fs.closeSync(fd);
    fs.renameSync(temporary, options.output);
  } catch (error) {
    try { fs.closeSync(fd); } catch (_) { /* already closed */ }
    fs.rmSync(temporary, { force: true });
    throw error;
  }
}

try {
  main();
} catch (error) {
  if (!(error instanceof InputError)) throw error;
  process.stderr.write(`flubber_frames: ${error.message}\n`);
  process.exit(2);
}
