// The deck editor: CodeMirror 6 with CSMP colouring, the column-72 guide, card-column status,
// and the run's diagnostics as lint markers at their card and column.

import { EditorState } from '@codemirror/state';
import {
  EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter,
  drawSelection, highlightSpecialChars,
} from '@codemirror/view';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { searchKeymap, highlightSelectionMatches } from '@codemirror/search';
import { setDiagnostics, lintGutter, lintKeymap, forEachDiagnostic } from '@codemirror/lint';
import { bracketMatching } from '@codemirror/language';
import { csmp } from './csmp-language.js';
import { columnToIndex, indexToColumn, includeCards, normalizePath, resolveInclude, TAB_SIZE } from './deck.js';

// The editor's look: a card is 80 columns of a fixed-width font; a line at column 72 marks
// where the statement field ends (columns 73-80 are greyed by the tokenizer).
const cardTheme = EditorView.theme({
  '&': { height: '100%', fontSize: '13px' },
  '.cm-scroller': { fontFamily: 'var(--mono)', lineHeight: '1.45' },
  '.cm-content': {
    // The guide: 6px is .cm-line's left padding, 72ch the statement columns.
    backgroundImage:
      'linear-gradient(90deg, transparent calc(6px + 72ch), #c8d1dc calc(6px + 72ch), ' +
      '#c8d1dc calc(7px + 72ch), #f6f7f9 calc(7px + 72ch), #f6f7f9 calc(6px + 80ch), ' +
      '#e3e7ec calc(6px + 80ch), #e3e7ec calc(7px + 80ch), transparent calc(7px + 80ch))',
    backgroundRepeat: 'no-repeat',
    minWidth: 'calc(12px + 80ch)',
  },
  '.cm-line': { paddingLeft: '6px' },
  '.cm-gutters': { backgroundColor: '#f6f8fa', borderRight: '1px solid #d0d7de' },
});

// A run key (Ctrl-Enter / Cmd-Enter) and the change listener are given by the page.
export function createEditor(parent, { doc = '', onChange, onRun, onCursor }) {
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightSpecialChars(),
        history(),
        drawSelection(),
        highlightActiveLine(),
        highlightSelectionMatches(),
        bracketMatching(),
        EditorState.tabSize.of(TAB_SIZE),
        csmp(),
        lintGutter(),
        cardTheme,
        keymap.of([
          { key: 'Mod-Enter', run: () => (onRun(), true), preventDefault: true },
          ...defaultKeymap, ...historyKeymap, ...searchKeymap, ...lintKeymap, indentWithTab,
        ]),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && onChange) onChange(u);
          if ((u.selectionSet || u.docChanged) && onCursor) onCursor(cursorCard(u.state));
        }),
      ],
    }),
  });
  return view;
}

// Line and card column of the cursor (tabs expanded), for the status line.
export function cursorCard(state) {
  const head = state.selection.main.head;
  const line = state.doc.lineAt(head);
  return { line: line.number, column: indexToColumn(line.text, head - line.from) };
}

export function setText(view, text) {
  view.dispatch({
    changes: { from: 0, to: view.state.doc.length, insert: text },
    selection: { anchor: 0 },
    scrollIntoView: true,
  });
}

// The module's diagnostics -> CodeMirror lint diagnostics. One in an INCLUDEd file is shown
// at the INCLUDE card that brings the file in, its own place named in the message.
export function toLint(state, file, diagnostics) {
  const doc = state.doc;
  const includes = includeCards(doc.toString()).map((c) => ({ ...c, path: resolveInclude(file, c.target) }));
  const out = [];
  for (const d of diagnostics) {
    let lineNo = d.line || 1;
    let column = d.column || 1;
    let message = d.message;
    if (d.file && normalizePath(d.file) !== normalizePath(file)) {
      const inc = includes.find((c) => c.path === d.file) || includes[0];
      message = `${d.file}:${d.line}:${d.column}: ${d.message}`;
      lineNo = inc ? inc.line : 1;
      column = 1;
    }
    lineNo = Math.min(Math.max(1, lineNo), doc.lines);
    const line = doc.line(lineNo);
    let from = line.from + columnToIndex(line.text, column);
    // Underline the word (or the character) the column points at; at the end of the card
    // ("expected ')'"), the word before it, so the mark can be seen and hovered.
    const rest = line.text.slice(from - line.from);
    const word = rest.match(/^[A-Za-z0-9$_.]+/);
    let to = Math.min(line.to, from + (word ? word[0].length : 1));
    if (/^\s*$/.test(rest) && line.text.trim()) {
      const before = line.text.slice(0, from - line.from).trimEnd();
      const last = before.match(/[A-Za-z0-9$_.]+$|.$/);
      to = line.from + before.length;
      from = to - (last ? last[0].length : 1);
    }
    out.push({
      from, to,
      severity: d.severity === 'note' ? 'info' : d.severity === 'warning' ? 'warning' : 'error',
      message,
      source: 'csmp',
    });
  }
  return out;
}

export function showDiagnostics(view, file, diagnostics) {
  view.dispatch(setDiagnostics(view.state, toLint(view.state, file, diagnostics)));
}

// Scrolls a line to the top of the editor without moving the cursor.
export function revealLine(view, lineNo) {
  const line = view.state.doc.line(Math.min(Math.max(1, lineNo), view.state.doc.lines));
  view.dispatch({ effects: EditorView.scrollIntoView(line.from, { y: 'start' }) });
}

export function goTo(view, lineNo, column = 1) {
  const doc = view.state.doc;
  const line = doc.line(Math.min(Math.max(1, lineNo), doc.lines));
  const pos = line.from + columnToIndex(line.text, column);
  view.dispatch({ selection: { anchor: pos }, scrollIntoView: true });
  view.focus();
}

// The lint markers now in the editor, by line: [{line, column, severity, message}].
export function lintMarkers(view) {
  const out = [];
  forEachDiagnostic(view.state, (d, from) => {
    const line = view.state.doc.lineAt(from);
    out.push({ line: line.number, column: indexToColumn(line.text, from - line.from), severity: d.severity, message: d.message });
  });
  return out;
}
