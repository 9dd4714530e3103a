// CSMP deck colouring for CodeMirror 6.
//
// A deck is read card by card, so a line-oriented StreamLanguage is the natural fit (a Lezer
// grammar would have to re-learn what the card reader already decides by column and by the
// first word of a card). The tokenizer follows interpreter/cards/card_reader.cpp:
//   - '*' in column 1 is a comment card (also between continuation cards);
//   - columns 73-80 are the sequence field: ignored by csmp, greyed here;
//   - a card ending in '...' continues on the next card;
//   - a leading number of up to 5 digits is a statement label ("10 CONTINUE");
//   - after STOP, cards are FORTRAN subprograms (fixed form, 'C' comments) until ENDJOB.
// Columns are counted after tab expansion to 8, as the card reader does (the editor's tabSize
// is 8 too, so stream.column() is the card column).

import { StreamLanguage, HighlightStyle, syntaxHighlighting } from '@codemirror/language';
import { Tag, tags as t } from '@lezer/highlight';

export const STATEMENT_COLUMNS = 72;

// Cards whose first word is a CSMP card keyword (the parser's spellings, abbreviations included).
const CARD_KEYWORDS = new Set(
  ('ABSERR CONST CONSTANT DECK DYNAMI DYNAMIC END ENDJOB ENDMAC ENDPRO ENDPROCEDURE FINISH FIXED ' +
    'FUNCTI FUNCTION INCON INCLUDE INITIA INITIAL LABEL MACRO MEMORY HISTORY COMMON METHOD NOSORT ' +
    'OUTPUT OVERLAY PAGE PARAM PARAMETER PREPAR PREPARE PRINT PROCED PROCEDURAL PROCEDURE PRTPLOT ' +
    'PRTPLT RANGE RELERR RENAME RESET SORT STOP STORAG STORAGE TABLE TERMIN TERMINAL TIMER TITLE')
    .split(' '),
);
// Cards whose operands are NAME=value data (the names are coloured as data names).
const DATA_CARDS = new Set('FUNCTION FUNCTI PARAM PARAMETER CONST CONSTANT INCON TIMER TABLE FINISH RELERR ABSERR'.split(' '));
// Cards whose rest is free text.
const TEXT_CARDS = new Set(['TITLE', 'LABEL']);
// Cards that hold a structure-statement-like header: MACRO FOUT=ZLAG(...), PROCEDURE A=P(B).
const HEADER_CARDS = new Set(['MACRO', 'PROCEDURE', 'PROCED']);

// FORTRAN statement keywords (procedural sections and subprograms after STOP).
const FORTRAN_KEYWORDS = new Set(
  ('IF GO TO GOTO CONTINUE DO CALL RETURN WRITE FORMAT REAL INTEGER LOGICAL DIMENSION ' +
    'SUBROUTINE FUNCTION END DOUBLE PRECISION DATA').split(' '),
);

// Built-in blocks and FORTRAN functions (README, "What a deck may use today").
const BLOCKS = new Set(
  ('INTGRL MODINT REALPL LEDLAG CMPXPL IMPL ZHOLD DELAY DERIV HSTRSS RST PULSE RNDGEN GAUSS ' +
    'STEP RAMP SINE IMPULS LIMIT INSW FCNSW OUTSW QNTZR DEADSP COMPAR AND NAND IOR NOR EOR NOT ' +
    'EQUIV AFGEN NLFGEN ABS IABS AINT INT IFIX NINT ANINT FLOAT REAL AMOD MOD AMAX0 AMAX1 MAX0 ' +
    'MAX1 AMIN0 AMIN1 MIN0 MIN1 MAX MIN SIGN ISIGN DIM IDIM SQRT EXP ALOG LOG ALOG10 LOG10 SIN ' +
    'COS TAN ATAN ATAN2 ARSIN ASIN ARCOS ACOS SINH COSH TANH DEBUG').split(' '),
);

// Tags of our own, so the theme can style what generic tags do not name.
export const csmpTags = {
  sequence: Tag.define(),   // columns 73-80
  cardKeyword: Tag.define(t.keyword),
  dataName: Tag.define(t.propertyName),
};

const DOT_OPERATOR = /^\.(?:EQ|NE|LT|LE|GT|GE|AND|OR|NOT|TRUE|FALSE)\./i;
// A number; '1.EQ.2' must leave '.EQ.' alone.
const NUMBER = /^(?:\d+(?:\.(?!(?:EQ|NE|LT|LE|GT|GE|AND|OR|NOT|TRUE|FALSE)\.)\d*)?|\.\d+)(?:[ED][+-]?\d+)?/i;
const NAME = /^[A-Z$][A-Z0-9$_]*/i;

function startState() {
  return {
    fortran: false,     // after STOP, until ENDJOB
    cont: false,        // the last statement card ended with '...'
    mode: 'stmt',       // the current card: 'stmt' | 'data' | 'list' | 'text' | 'fortran' | 'include'
    lhs: false,         // still before the '=' of a structure statement
    depth: 0,           // parenthesis depth (an '=' inside parentheses is not the statement's)
    first: true,        // the next word is the card's first
  };
}

function copyState(s) {
  return { ...s };
}

// Never let a token run past column 72: the rest of the card is the sequence field.
function clip(stream, startColumn) {
  const end = startColumn + (stream.pos - stream.start);
  if (end > STATEMENT_COLUMNS) stream.backUp(end - STATEMENT_COLUMNS);
}

// True if only blanks (or the sequence field) follow the current position on this card.
function restIsBlank(stream) {
  const rest = stream.string.slice(stream.pos);
  const col = stream.column() + (stream.pos - stream.start);
  const inCard = rest.slice(0, Math.max(0, STATEMENT_COLUMNS - col));
  return /^\s*$/.test(inCard);
}

function startCard(state) {
  const continuing = state.cont;
  state.cont = false;
  if (!continuing) {
    state.mode = 'stmt';
    state.lhs = true;
    state.depth = 0;
    state.first = true;
  }
}

function token(stream, state) {
  const col = stream.column();
  if (col >= STATEMENT_COLUMNS) {
    stream.skipToEnd();
    return 'sequence';
  }

  if (stream.sol()) {
    if (state.fortran) {
      // Fixed form: 'C' or '*' in column 1 is a comment; ENDJOB ends the subprograms.
      if (/^\s*ENDJOB\s*$/i.test(stream.string.slice(0, STATEMENT_COLUMNS))) {
        stream.eatSpace();
        stream.match(NAME);
        state.fortran = false;
        state.cont = false;
        return 'cardKeyword';
      }
      if (/^[Cc*]/.test(stream.string)) {
        stream.skipToEnd();
        return 'comment';
      }
      Object.assign(state, { mode: 'stmt', lhs: true, depth: 0, first: true });
    } else if (stream.peek() === '*') {
      // A comment card; '*CSMP NATIVE ...' is a directive to csmp hidden in a comment.
      const directive = /^\*CSMP\b/i.test(stream.string);
      stream.skipToEnd();
      return directive ? 'meta' : 'comment';
    } else if (/^\s*$/.test(stream.string.slice(0, STATEMENT_COLUMNS))) {
      // A blank card inside continuations keeps the statement open (card_reader does the same).
      stream.eatSpace();
      if (stream.eol()) return null;
    } else {
      startCard(state);
    }
  }

  if (stream.eatSpace()) return null;

  if (state.fortran) {
    // Statement label in columns 1-5, continuation mark in column 6.
    if (col < 5 && state.first && stream.match(/^\d+/)) {
      clip(stream, col);
      return 'labelName';
    }
    if (col === 5 && state.first && !/[\s0]/.test(stream.peek())) {
      stream.next();
      return 'meta';
    }
  }

  if (state.mode === 'text') {
    stream.pos = Math.min(stream.string.length, stream.pos + (STATEMENT_COLUMNS - col));
    clip(stream, col);
    return 'string';
  }

  if (state.mode === 'include') {
    stream.match(/^\S+/);
    clip(stream, col);
    return 'string';
  }

  // '...' at the end of the card: the statement goes on on the next card.
  if (stream.match('...')) {
    if (restIsBlank(stream)) {
      state.cont = true;
      return 'meta';
    }
    return 'operator';
  }

  if (stream.match(DOT_OPERATOR)) return 'operatorKeyword';

  // A statement label opens a card: up to 5 digits, a blank, then the statement.
  if (state.first && !state.fortran && stream.match(/^\d{1,5}(?=\s+\S)/)) {
    return 'labelName';
  }

  if (stream.match(NUMBER)) {
    clip(stream, col);
    state.first = false;
    return 'number';
  }

  if (stream.match(/^'[^']*'?/)) {
    clip(stream, col);
    return 'string';
  }

  const word = stream.match(NAME);
  if (word) {
    clip(stream, col);
    const name = word[0].toUpperCase();
    const wasFirst = state.first;
    state.first = false;
    const next = stream.string.slice(stream.pos).match(/^\s*(.)/);
    const nextChar = next ? next[1] : '';

    if (wasFirst && nextChar !== '=') {
      if (!state.fortran && CARD_KEYWORDS.has(name) && nextChar !== ',') {
        if (name === 'STOP' && restIsBlank(stream)) state.fortran = true;
        if (DATA_CARDS.has(name)) state.mode = 'data';
        else if (TEXT_CARDS.has(name)) state.mode = 'text';
        else if (name === 'INCLUDE') state.mode = 'include';
        else if (HEADER_CARDS.has(name)) { state.mode = 'stmt'; state.lhs = true; }
        else state.mode = 'list';
        return 'cardKeyword';
      }
      if (FORTRAN_KEYWORDS.has(name)) {
        state.mode = 'fortran';
        return 'controlKeyword';
      }
    }
    if (state.mode === 'fortran' && FORTRAN_KEYWORDS.has(name) && nextChar !== '=') {
      return 'controlKeyword';
    }
    if (state.mode === 'data') return nextChar === '=' || nextChar === '(' ? 'dataName' : 'variableName';
    if (nextChar === '(' && !(state.lhs && state.depth === 0 && /^\s*\([^)]*\)\s*=/.test(stream.string.slice(stream.pos)))) {
      return BLOCKS.has(name) ? 'standardFunction' : 'function';
    }
    if (state.mode === 'stmt' && state.lhs && state.depth === 0) return 'definition';
    return 'variableName';
  }

  const ch = stream.next();
  state.first = false;
  if (ch === '(') { state.depth++; return 'paren'; }
  if (ch === ')') { state.depth = Math.max(0, state.depth - 1); return 'paren'; }
  if (ch === '=') {
    if (state.depth === 0) state.lhs = false;
    return 'operator';
  }
  if ('+-*/'.includes(ch)) return 'operator';
  if (ch === ',') return 'punctuation';
  return null;
}

export const csmpStreamParser = {
  name: 'csmp',
  startState,
  copyState,
  token,
  blankLine() {},
  languageData: { commentTokens: { line: '*' } },
  tokenTable: {
    sequence: csmpTags.sequence,
    cardKeyword: csmpTags.cardKeyword,
    dataName: csmpTags.dataName,
    controlKeyword: t.controlKeyword,
    operatorKeyword: t.operatorKeyword,
    labelName: t.labelName,
    definition: t.definition(t.variableName),
    standardFunction: t.standard(t.function(t.variableName)),
    function: t.function(t.variableName),
  },
};

export const csmpLanguage = StreamLanguage.define(csmpStreamParser);

export const csmpHighlight = HighlightStyle.define([
  { tag: t.comment, color: '#6a737d', fontStyle: 'italic' },
  { tag: t.meta, color: '#8250df' },
  { tag: csmpTags.cardKeyword, color: '#0550ae', fontWeight: 'bold' },
  { tag: t.controlKeyword, color: '#a626a4', fontWeight: 'bold' },
  { tag: t.operatorKeyword, color: '#a626a4' },
  { tag: t.labelName, color: '#b35900', fontWeight: 'bold' },
  { tag: t.definition(t.variableName), color: '#116329', fontWeight: 'bold' },
  { tag: csmpTags.dataName, color: '#953800' },
  { tag: t.standard(t.function(t.variableName)), color: '#0a6eb4' },
  { tag: t.function(t.variableName), color: '#6639ba' },
  { tag: t.number, color: '#cf222e' },
  { tag: t.string, color: '#0a3069' },
  { tag: t.operator, color: '#57606a' },
  { tag: csmpTags.sequence, color: '#aab2bb', backgroundColor: '#f3f4f6' },
]);

export function csmp() {
  return [csmpLanguage, syntaxHighlighting(csmpHighlight)];
}
