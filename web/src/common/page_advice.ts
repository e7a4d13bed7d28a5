// The core's messages end with advice for its command line and the npm package ("--no-mirror;
// npm mirror: false", "--joint-map FILE"), which a user of this page cannot follow: each such
// piece is rewritten into what to do here; the rest of the message is kept as the core wrote it.

const section2 = '“2. Distances and analysis”';

/** [the core's advice (cpp/align/banded_dp.cpp, cpp/mocap/*.cpp, cpp/study/motion_study.cpp), the page's]. */
const kAdvice: readonly (readonly [RegExp, string])[] = [
  [
    /; use fewer samples \(--samples-per-second, npm samplesPerSecond\) or a higher limit \(--max-table-mib, npm maxTableMiB\); the exact DP \(--exact, npm exact: true\) needs far more than the default multi-resolution DP/,
    `; choose a lower Resolution in ${section2}, or a shorter frame range (Start / End in the motion table); the lieshape CLI takes a higher limit (--max-table-mib)`,
  ],
  [
    /; choose joints with --joints in the CLI or the 'joints' option in the package\)/,
    `; choose another Preset in ${section2}, or remove this motion from the table; the lieshape CLI chooses joints with --joints)`,
  ],
  [
    /list them in a mapping file, lines 'canonical<TAB>joint name' \(CLI: --joint-map FILE; npm package: the jointMap option\), or, in `lieshape distances`, compare only the joints every clip has \(--joints available\) or every joint of one shared skeleton \(--joints all\)/,
    'rename them to CMU’s names in the file, or remove this motion from the table (this page takes no joint-mapping file; the lieshape CLI does: --joint-map FILE)',
  ],
  [/ \(--no-mirror; npm mirror: false\)/, ` (untick “Mirror DP” and set “Log-signature mirror” to off in ${section2})`],
  [/map its joints \(--joint-map\) or leave/, 'rename its joints to CMU’s names, or leave'],
  [/use --preset default/, `choose the “default” Preset in ${section2}`],
  [/ \(e\.g\. --joints thesis\)/, ` (the “default” Preset in ${section2})`],
];

/** `message` with the core's CLI / npm advice replaced by what to do in this page. */
export function pageAdvice(message: string): string {
  return kAdvice.reduce((m, [cli, page]) => m.replace(cli, page), message);
}
