#!/usr/bin/env node
// The page's logic without a browser: node tests/web/page_logic_test.mjs
// (after `npm ci --prefix web`). Share links, INCLUDE paths, card columns, the time-grid merge
// of the charts, and the CSMP tokenizer's colouring of the shipped decks' cards.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
// Exit 77 (CTest: skipped) without web/node_modules (tools/setup --web runs npm ci): the
// tokenizer (web/src/csmp-language.js) imports @codemirror/language and @lezer/highlight. The
// check comes before any import of web/src, all dynamic: a static import of a missing package
// fails while the module is linked, before any line of it runs.
const modules = path.join(repo, 'web/node_modules');
for (const pkg of ['@codemirror/language', '@lezer/highlight']) {
  if (!fs.existsSync(path.join(modules, pkg, 'package.json'))) {
    console.log(`no ${pkg} in ${modules} (tools/setup --web installs it): skipped`);
    process.exit(77);
  }
}
const src = (f) => import(pathToFileURL(path.join(repo, 'web/src', f)).href);

const { normalizePath, resolveInclude, includeClosure, columnToIndex, indexToColumn, deckTitle, sliderRange, mergeParameters } = await src('deck.js');
const { encodeDeck, decodeDeck, fragmentFor, parseFragment } = await src('share.js');
const { alignCurves } = await src('align.js');
const { csmpStreamParser } = await src('csmp-language.js');
const { StringStream } = await import(pathToFileURL(path.join(repo, 'web/node_modules/@codemirror/language/dist/index.js')).href);

let count = 0;
async function test(name, fn) {
  await fn();
  count++;
  console.log(`ok   ${name}`);
}

await test('paths: INCLUDE is relative to the deck', () => {
  assert.equal(normalizePath('examples/fa18/../../models/fa18/fa18.csmp'), 'models/fa18/fa18.csmp');
  assert.equal(resolveInclude('examples/fa18/fig4_01.csmp', '../../models/fa18/fa18.csmp'), 'models/fa18/fa18.csmp');
  assert.equal(resolveInclude('deck.csmp', 'models/x.csmp'), 'models/x.csmp');
  const files = { 'models/a.csmp': 'INCLUDE b.csmp\nEND\n', 'models/b.csmp': 'X=1\n', 'models/c.csmp': '' };
  assert.deepEqual(Object.keys(includeClosure('examples/d.csmp', '* INCLUDE x\n INCLUDE ../models/a.csmp\n', files)).sort(),
    ['models/a.csmp', 'models/b.csmp']);
  // An INCLUDE after STOP is FORTRAN, not a card.
  assert.deepEqual(includeClosure('d.csmp', 'STOP\nINCLUDE models/a.csmp\n', files), {});
});

await test('card columns: tabs expand to 8', () => {
  assert.equal(columnToIndex('ABC', 2), 1);
  assert.equal(columnToIndex('\tX=1', 9), 1);    // the tab covers columns 1-8
  assert.equal(columnToIndex('A\tX=1', 9), 2);
  assert.equal(indexToColumn('A\tX=1', 2), 9);
  assert.equal(columnToIndex('short', 40), 5);   // past the end: the end
});

await test('deck titles and slider ranges', () => {
  assert.equal(deckTitle('* HELLO\nTITLE MY DECK\n'), 'MY DECK');
  assert.equal(deckTitle('*  A COMMENT\nX=1\n'), 'A COMMENT');
  assert.deepEqual(sliderRange(8), { min: 0, max: 16, step: 0.02 });
  assert.deepEqual(sliderRange(-2), { min: -4, max: 0, step: 0.01 });
  assert.equal(sliderRange(0).min, -1);
});

await test('data values: one per name, the last card wins, the deck\'s own first', () => {
  const list = [
    { name: 'PS', value: 1, file: 'models/m.csmp', line: 3 },
    { name: 'PR1A', value: 0, file: 'models/m.csmp', line: 4 },
    { name: 'PR1A', value: 6, file: 'examples/d.csmp', line: 43 },
  ];
  assert.deepEqual(mergeParameters(list, 'examples/d.csmp').map((p) => [p.name, p.value, p.line]),
    [['PR1A', 6, 43], ['PS', 1, 3]]);
});

await test('share links round-trip, unmodified examples by name', async () => {
  const state = { file: 'examples/x.csmp', text: 'TITLE T\n'.repeat(200) + 'ÄÖ', set: { K: 2.5 } };
  const enc = await encodeDeck(state);
  assert.match(enc, /^[A-Za-z0-9_-]+$/);
  assert.ok(enc.length < 200, `compressed: ${enc.length}`);
  assert.deepEqual(await decodeDeck(enc), state);
  assert.equal(await fragmentFor({ file: 'a.csmp', text: 'X', set: {} }, { 'a.csmp': 'X' }), '#example=a.csmp');
  const f = await fragmentFor({ file: 'a.csmp', text: 'Y', set: {} }, { 'a.csmp': 'X' });
  assert.deepEqual((await parseFragment(f)).deck, { file: 'a.csmp', text: 'Y' });
  assert.deepEqual(await parseFragment('#example=examples%2Fa.csmp'), { example: 'examples/a.csmp' });
  assert.equal(await parseFragment('#other'), null);
});

await test('charts: runs on different time grids share one x array', () => {
  const same = alignCurves([{ time: [0, 1, 2], values: [1, 2, 3] }, { time: [0, 1, 2], values: [4, NaN, 6] }]);
  assert.deepEqual(same, { x: [0, 1, 2], ys: [[1, 2, 3], [4, null, 6]] });
  const merged = alignCurves([{ time: [0, 1, 2], values: [1, 2, 3] }, { time: [0, 0.5, 1, 1, 1.5], values: [5, 6, 7, 8, 9] }]);
  assert.deepEqual(merged.x, [0, 0.5, 1, 1, 1.5, 2]);
  assert.deepEqual(merged.ys[0], [1, null, 2, null, null, 3]);
  assert.deepEqual(merged.ys[1], [5, 6, 7, 8, 9, null]);
});

// The tokenizer over a deck: [[line, [[text, style]...]]...]
function tokenize(text) {
  const state = csmpStreamParser.startState(8);
  const out = [];
  for (const line of text.split('\n')) {
    const tokens = [];
    if (line === '') { csmpStreamParser.blankLine(state); out.push(tokens); continue; }
    const stream = new StringStream(line, 8, 2);
    while (!stream.eol()) {
      const style = csmpStreamParser.token(stream, state);
      if (stream.pos === stream.start) throw new Error(`no progress at ${stream.pos} of ${line}`);
      tokens.push([stream.current(), style]);
      stream.start = stream.pos;
    }
    out.push(tokens);
  }
  return out;
}
const styleOf = (tokens, text) => (tokens.find(([t]) => t === text) || [])[1];

await test('colouring: comments, card keywords, outputs, numbers, labels, sequence field', () => {
  const deck = [
    '* A COMMENT CARD',
    'TITLE SOME TEXT, 1.0',
    'PARAMETER K=8.0, C=(0.1, 0.2)',
    '      X    = INTGRL(0.0, XD)                                            SEQ00010',
    'A, B = F(X)',
    'PRINT X, XD, ...',
    '      A',
    'MACRO FOUT=ZLAG(FIN)',
    'PROCEDURAL',
    'IF (IMP.NE. 1.0) GO TO 10',
    '10 CONTINUE',
    'STOP',
    '      FUNCTION F7(QC)',
    'C     A FORTRAN COMMENT',
    '   10 F7 = 2.0',
    'ENDJOB',
  ].join('\n');
  const t = tokenize(deck);
  assert.equal(t[0][0][1], 'comment');
  assert.equal(styleOf(t[1], 'TITLE'), 'cardKeyword');
  assert.equal(styleOf(t[1], 'SOME TEXT, 1.0'), 'string');
  assert.equal(styleOf(t[2], 'PARAMETER'), 'cardKeyword');
  assert.equal(styleOf(t[2], 'K'), 'dataName');
  assert.equal(styleOf(t[2], '8.0'), 'number');
  assert.equal(styleOf(t[3], 'X'), 'definition');
  assert.equal(styleOf(t[3], 'INTGRL'), 'standardFunction');
  assert.equal(styleOf(t[3], 'XD'), 'variableName');
  assert.equal(styleOf(t[3], 'SEQ00010'), 'sequence');
  assert.equal(styleOf(t[4], 'A'), 'definition');
  assert.equal(styleOf(t[4], 'B'), 'definition');
  assert.equal(styleOf(t[4], 'F'), 'function');
  assert.equal(styleOf(t[5], '...'), 'meta');
  assert.equal(styleOf(t[6], 'A'), 'variableName');      // a PRINT continuation, not an output
  assert.equal(styleOf(t[7], 'FOUT'), 'definition');
  assert.equal(styleOf(t[9], 'IF'), 'controlKeyword');
  assert.equal(styleOf(t[9], '.NE.'), 'operatorKeyword');
  assert.equal(styleOf(t[9], 'GO'), 'controlKeyword');
  assert.equal(styleOf(t[10], '10'), 'labelName');
  assert.equal(styleOf(t[10], 'CONTINUE'), 'controlKeyword');
  assert.equal(styleOf(t[11], 'STOP'), 'cardKeyword');
  assert.equal(styleOf(t[12], 'FUNCTION'), 'controlKeyword');
  assert.equal(t[13][0][1], 'comment');
  assert.equal(styleOf(t[14], '10'), 'labelName');
  assert.equal(styleOf(t[14], 'F7'), 'definition');
  assert.equal(styleOf(t[15], 'ENDJOB'), 'cardKeyword');
});

await test('colouring: every shipped deck tokenizes, nothing past column 72 but the sequence field', () => {
  const decks = ['examples', 'examples/tutorial', 'examples/fa18', 'models/fa18']
    .flatMap((d) => fs.existsSync(path.join(repo, d)) ? fs.readdirSync(path.join(repo, d)).filter((f) => f.endsWith('.csmp')).map((f) => path.join(repo, d, f)) : []);
  assert.ok(decks.length > 10);
  for (const file of decks) {
    const t = tokenize(fs.readFileSync(file, 'utf8'));
    t.forEach((tokens, i) => {
      let col = 0;
      for (const [text, style] of tokens) {
        if (col >= 72 && style !== 'sequence' && style !== 'comment' && style !== 'meta' && text.trim()) {
          assert.fail(`${path.relative(repo, file)}:${i + 1}: '${text}' (${style}) past column 72`);
        }
        col += text.length;
      }
    });
  }
});

console.log(`\nall ${count} page logic tests passed`);
