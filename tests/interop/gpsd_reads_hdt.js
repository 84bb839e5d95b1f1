// Interop: gpsd 3.22 (Debian's gpsd, fed by gpsfake from gpsd-clients) reads the heading sentence
// of a real simulated run. gpsfake -1 -q -p plays the host log once to a gpsd of its own and
// prints what a watching client gets: gpsd's NMEA echo and its JSON reports. The heading comes as
// {"class":"ATT","heading":...} (3 decimals); gpsd's sentence lexer accepts HC, GP, IN, GN (and a
// few more) before HDT but drops HE, the north-seeking gyro's talker, so it never sees $HEHDT:
// the reason the talker is selectable (docs/protocols.md).
//   node gpsd_reads_hdt.js --northfinder PATH --talker HC|GP|IN|GN|HE [--fault --scenario-dir DIR]
'use strict';

const { execFileSync } = require('node:child_process');
const { options, simulate, check } = require('./host_stream');

const o = options(process.argv);
const { run, log, lines } = simulate(o);
// -1 once, -q quiet, -p watch and print to stdout; gpsd's own stderr (no D-Bus here) is dropped.
// Under load gpsfake now and then gets no answer from its gpsd: it connects once gpsd's control
// socket exists, which gpsd makes before it listens ("Connection refused", about one run in twenty
// with both cores busy), or waits to its timeout (seen once beside two rtl runs; alone it takes
// 2 s). Such an attempt, with no VERSION report, is made again, three attempts in all, and says so.
function play() {
  try {
    // SIGKILL at the timeout: a hung gpsfake can ignore SIGTERM.
    return execFileSync('gpsfake', ['-1', '-q', '-p', log], { encoding: 'utf8', timeout: 30000, killSignal: 'SIGKILL',
                                                             stdio: ['ignore', 'pipe', 'ignore'] });
  } catch (e) {
    return e.stdout || '';
  }
}
let out = '';
for (let attempt = 1; attempt <= 3; ++attempt) {
  out = play();
  if (out.includes('"class":"VERSION"')) break;
  console.log(`gpsfake attempt ${attempt}: no VERSION report from gpsd${attempt < 3 ? ', again' : ''}`);
}
const reports = [];
const echoed = [];
for (const l of out.split('\n')) {
  if (l.startsWith('{')) reports.push(JSON.parse(l));
  else if (l.startsWith('$')) echoed.push(l.trim());
}
const version = reports.find((r) => r.class === 'VERSION');
check(version && version.release === '3.22', `gpsd ${version ? version.release : '(no VERSION report)'} answered`);
const headings = reports.filter((r) => typeof r.heading === 'number');
console.log(`gpsd: ${reports.length} JSON reports, ${headings.length} with a heading ` +
            `(${[...new Set(headings.map((r) => r.class))].join(', ') || 'none'}), ${echoed.length} sentences echoed`);
const hdtLines = lines.filter((l) => l.startsWith(`$${o.talker}HDT,`));
if (o.talker === 'HE') {
  check(run.hdt.heading_deg !== null, `the run sent its heading as ${run.hdt.sentence}`);
  check(!echoed.some((l) => l.startsWith('$HEHDT')), `gpsd's lexer drops the run's $HEHDT (${hdtLines.length} line(s): not even echoed)`);
  check(echoed.some((l) => l.startsWith('$PNSK')), 'while it passes the project\'s $PNSK... sentences on');
  check(headings.length === 0, 'gpsd reports no heading from $HEHDT');
} else if (run.hdt.heading_deg === null) {
  check(run.state === 'FAULT', 'the run ended in FAULT');
  check(echoed.includes(run.hdt.sentence), `gpsd took ${run.hdt.sentence}`);
  check(headings.length === 0, 'gpsd reports no heading from the empty heading sentences');
} else {
  check(echoed.includes(run.hdt.sentence), `gpsd took ${run.hdt.sentence}`);
  const att = headings.filter((r) => r.class === 'ATT');
  if (check(att.length >= 1, 'gpsd reports an ATT with a heading')) {
    const h = att[att.length - 1].heading;
    check(Math.abs(h - run.hdt.heading_deg) <= 0.0005 + 1e-9,
          `ATT.heading ${h} = the sentence's ${run.hdt.heading_deg.toFixed(4)} to gpsd's 3 decimals`);
    check(Math.round(run.hdt.heading_deg * 1e4) === Math.round(run.heading_deg * 1e4),
          `= $PNSKHDG's heading ${run.heading_deg.toFixed(4)}`);
  }
}
console.log(process.exitCode ? 'FAIL' : 'PASS');
