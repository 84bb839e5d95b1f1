// Interop: Signal K's NMEA 0183 parser (npm @signalk/nmea0183-signalk, pinned by
// package-lock.json, installed by scripts/bootstrap) reads the heading sentence of a real
// simulated run: navigation.headingTrue (radians) from the last $xxHDT equals the run's heading
// to the sentence's 4 decimals; at FAULT the empty heading sentence gives no heading.
//   node signalk_reads_hdt.js --northfinder PATH [--talker HE] [--fault --scenario-dir DIR]
'use strict';

const Parser = require('@signalk/nmea0183-signalk');
const { options, simulate, check } = require('./host_stream');

const o = options(process.argv);
const { run, lines } = simulate(o);
const parser = new Parser();
// Every line the host received, in order. The parser gives nothing (null) for what it has no hook
// for (the project's $PNSK... sentences) and for an HDT with an empty heading; it throws for a
// line that is not a valid sentence.
const headings = [];
let nothing = 0;
let refused = 0;
let lastDelta;
for (const line of lines) {
  let delta = null;
  try {
    delta = parser.parse(line);
  } catch (e) {
    ++refused;
    console.log(`refused: ${line}: ${e.message}`);
  }
  lastDelta = delta;
  if (!delta) ++nothing;
  for (const u of (delta && delta.updates) || [])
    for (const v of u.values || [])
      if (v.path === 'navigation.headingTrue') headings.push({ line, deg: (v.value * 180) / Math.PI, source: u.source });
}
console.log(`signalk: ${headings.length} headingTrue values, ${nothing} lines gave nothing, ${refused} refused`);
check(refused === 0, 'every line the host received is a valid sentence to Signal K');
const last = lines[lines.length - 1];
check(last === run.hdt.sentence, `the host's last line is the heading sentence ${run.hdt.sentence}`);
if (run.hdt.heading_deg === null) {
  check(run.state === 'FAULT' && run.heading_deg === null, 'the run ended in FAULT without a heading');
  check(lastDelta === null, `Signal K gives nothing for ${last}`);
  check(headings.length === 0, 'nor a heading from any line of the run');
} else if (check(headings.length >= 1, 'Signal K decodes a navigation.headingTrue')) {
  const h = headings[headings.length - 1];
  check(h.line === last, `from the last line, ${h.line}`);
  check(h.source && h.source.talker === o.talker && h.source.sentence === 'HDT',
        `its source is talker ${o.talker}, sentence HDT (${JSON.stringify(h.source)})`);
  // Signal K divides by 57.2957795 (deg per rad, to 1.3e-9 relative): within 5e-7 deg over 0-360.
  check(Math.abs(h.deg - run.hdt.heading_deg) < 1e-6,
        `headingTrue ${h.deg.toFixed(9)} deg = the sentence's ${run.hdt.heading_deg.toFixed(4)}`);
  check(Math.round(h.deg * 1e4) === Math.round(run.heading_deg * 1e4),
        `= $PNSKHDG's heading ${run.heading_deg.toFixed(4)} to 4 decimals`);
}
console.log(process.exitCode ? 'FAIL' : 'PASS');
