// A real simulated run's host stream for the interop tests: `northfinder simulate` (the firmware
// on the model FPGA and plant) with --json and --host-log, so a client reads what the firmware
// sent, not a hand-written line. Used by gpsd_reads_hdt.js and signalk_reads_hdt.js.
'use strict';

const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

// --northfinder PATH --talker XX [--fault] [--scenario-dir DIR] from the command line.
function options(argv) {
  const o = { talker: 'HE', fault: false };
  for (let i = 2; i < argv.length; ++i) {
    if (argv[i] === '--northfinder') o.northfinder = argv[++i];
    else if (argv[i] === '--talker') o.talker = argv[++i];
    else if (argv[i] === '--scenario-dir') o.scenarioDir = argv[++i];
    else if (argv[i] === '--fault') o.fault = true;
    else throw new Error(`unknown argument ${argv[i]}`);
  }
  if (!o.northfinder) throw new Error('--northfinder PATH is required');
  if (o.fault && !o.scenarioDir) throw new Error('--fault needs --scenario-dir');
  return o;
}

// Runs the firmware and returns {run (the --json object), log (the host log's path), lines}.
// A heading run: 2 x 20 s dwells at heading 45 (about 0.3 s), the talker from --heading-talker.
// A fault run: the shipped tilt_range scenario with output.heading_talker set (the scenario file's
// field), which ends at the seek with an empty heading sentence.
function simulate(o) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'nf-interop-'));
  process.on('exit', () => fs.rmSync(dir, { recursive: true, force: true }));
  const log = path.join(dir, 'host.log');
  let args;
  if (o.fault) {
    const scenario = JSON.parse(fs.readFileSync(path.join(o.scenarioDir, 'fault_tilt_range.json'), 'utf8'));
    scenario.output = { heading_talker: o.talker };
    const file = path.join(dir, 'scenario.json');
    fs.writeFileSync(file, JSON.stringify(scenario));
    args = ['simulate', '--quiet', '--json', '--scenario', file, '--host-log', log];
  } else {
    args = ['simulate', '--quiet', '--json', '--heading-deg', '45', '--dwell-s', '20', '--seed', '7',
            '--heading-talker', o.talker, '--host-log', log];
  }
  // Exit status 0: the run ended as expected, its own HDT check included.
  const run = JSON.parse(execFileSync(o.northfinder, args, { encoding: 'utf8' }));
  const lines = fs.readFileSync(log, 'utf8').split('\r\n').filter((l) => l.length > 0);
  if (lines.length === 0 || JSON.stringify(lines) !== JSON.stringify(run.sentences))
    throw new Error(`${log} does not hold the run's sentences`);
  if (!run.hdt || run.hdt.talker !== o.talker) throw new Error(`the run's heading sentence is not $${o.talker}HDT`);
  console.log(`run: ${run.state}, heading ${run.heading_deg === null ? 'none' : run.heading_deg.toFixed(4)}, ` +
              `${lines.length} host lines, last ${lines[lines.length - 1]}`);
  return { run, log, lines };
}

// The verdict: prints what was checked, exits 1 at the first failure.
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) process.exitCode = 1;
  return ok;
}

module.exports = { options, simulate, check };
