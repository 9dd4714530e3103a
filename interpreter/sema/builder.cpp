// The model builder: each card to its family, segment cards, and the checks at the deck's end.
#include "sema/model_builder.hpp"

namespace csmp::sema::detail {

// Generated names (ZZ1000, ZZ1001, ... as CSMP III numbers them) skip every name the deck
// itself writes, so a deck's own ZZ1000 never collides with one.
void ModelBuilder::reserve_deck_names(const std::vector<ast::Card>& cards) {
    for (const auto& c : cards) {
        if (const auto* a = std::get_if<ast::Assignment>(&c.body)) {
            for (const auto& t : a->targets)
                reserved_.insert(t.id);
            for_each_name(a->value, [&](const ast::Name& n) { reserved_.insert(n.id); });
        } else if (const auto* d = std::get_if<std::vector<ast::DataItem>>(&c.body)) {
            for (const auto& item : *d)
                reserved_.insert(item.name.id);
        }
    }
}

std::string ModelBuilder::generated_name() {
    std::string n;
    do
        n = "ZZ" + std::to_string(next_generated_++);
    while (reserved_.count(n));
    return n;
}

// ---- cards --------------------------------------------------------------------------
void ModelBuilder::card(ast::Card& c) {
    if (stopped_) {
        if (c.kind != CardKind::Endjob) {
            error(c, first_offset(c),
                  "statement after STOP (only FORTRAN subprograms and ENDJOB may follow STOP)");
        }
        return;
    }
    if (open_macro_) {
        macro_body_card(c);
        return;
    }
    if (open_procedure_) {
        procedure_body_card(c);
        return;
    }
    if (open_nosort_) {
        if (c.kind == CardKind::Fortran) {
            read_procedural(c, open_nosort_->block.statements, open_nosort_->block.cards);
            return;
        }
        close_nosort();
    }
    switch (c.kind) {
    case CardKind::Assignment: assignment(c); break;
    case CardKind::Macro: macro_header(c); break;
    case CardKind::Procedure: procedure_header(c); break;
    case CardKind::Procedural:
        error(c, first_offset(c), "a bare PROCEDURAL card belongs inside a MACRO body");
        break;
    case CardKind::Endpro: error(c, first_offset(c), "ENDPRO without PROCEDURE"); break;
    case CardKind::Fortran:
        // FORTRAN among TERMINAL's statements, or a NOSORT section going on after a data or
        // control card: a procedural run of its own.
        open_nosort_ = std::make_unique<OpenProcedure>();
        open_nosort_->block.name = current_ == SectionKind::Terminal ? "TERMINAL" : "NOSORT";

        open_nosort_->where = where(c, first_offset(c));
        read_procedural(c, open_nosort_->block.statements, open_nosort_->block.cards);
        break;

    case CardKind::Endmac: error(c, first_offset(c), "ENDMAC without MACRO"); break;
    case CardKind::Initial: segment(c, SectionKind::Initial); break;
    case CardKind::Dynamic: segment(c, SectionKind::Dynamic); break;
    case CardKind::Terminal: segment(c, SectionKind::Terminal); break;
    case CardKind::Nosort: open_nosort(c); break;
    case CardKind::Sort: break; // the NOSORT section (if any) was closed by this card
    case CardKind::End: end_card(c); break;
    case CardKind::Stop: stop_card(c); break;
    case CardKind::Endjob: break;
    case CardKind::Parameter:
    case CardKind::Constant:
    case CardKind::Incon: data_card(c); break;
    case CardKind::Function: table_card(c); break;
    case CardKind::Timer: settings(c, run().timer); break;
    case CardKind::Relerr: settings(c, run().relerr); break;
    case CardKind::Abserr: settings(c, run().abserr); break;
    case CardKind::Method: method_card(c); break;
    case CardKind::Print: print_card(c); break;
    case CardKind::Title: run().title = std::get<std::string>(c.body); break;
    case CardKind::Finish: finish_card(c); break;
    case CardKind::OutputRequest:
        if (const auto* text = std::get_if<std::string>(&c.body)) {
            read_output_card(c.keyword, *text, run(), deck_, stmt(c),
                             stmt(c).text.size() - text->size(), sink_);
        }
        break;

    case CardKind::Storage:
    case CardKind::Fixed: break; // read before the first card (declare_arrays)
    case CardKind::Table: data_card(c); break;
    }
}

// Segment order INITIAL -> DYNAMIC -> TERMINAL (csmp-language.md §1.1).
void ModelBuilder::segment(const ast::Card& c, SectionKind k) {
    if (after_first_end_) {
        error(c, first_offset(c), "the model structure cannot change after the first END card");
        return;
    }
    const bool statements_before =
        !seen_segment_ && structure_statements_ > 0 && k == SectionKind::Initial;
    if (statements_before || (seen_segment_ && static_cast<int>(k) <= static_cast<int>(current_))) {
        error(c, first_offset(c),
              c.keyword + " is out of sequence (CSMP STATEMENT OUT OF SEQUENCE): segments come in "
                          "the order INITIAL, DYNAMIC, TERMINAL, each once");
        return;
    }
    if (k == SectionKind::Terminal && current_ == SectionKind::Initial && seen_segment_) {
        // INITIAL directly followed by TERMINAL: there is no DYNAMIC segment.
        warning(c, first_offset(c), "TERMINAL follows INITIAL: the deck has no DYNAMIC segment");
    }
    close_implicit_loop_at_section_end();
    barrier_.clear();
    current_ = k;
    seen_segment_ = true;
}

void ModelBuilder::finish_deck() {
    if (open_nosort_) close_nosort();
    close_implicit_loop_at_section_end();
    if (open_macro_) {
        sink_.error(open_macro_->where.loc, "MACRO " + open_macro_->name + " has no ENDMAC",
                    open_macro_->where.card);
        open_macro_.reset();
    }
    if (open_procedure_) {
        sink_.error(open_procedure_->where.loc,
                    "PROCEDURE " + open_procedure_->block.name + " has no ENDPRO",
                    open_procedure_->where.card);
        open_procedure_.reset();
    }
    RunBlock& last = model_.runs.back();
    const bool last_has_cards = !last.data.empty() || !last.timer.empty() || last.method ||
                                last.print || last.title || last.finish || !last.relerr.empty() ||
                                !last.abserr.empty() || !last.tables.empty();

    if (!after_first_end_) {
        // No END at all: run the deck once, as if END stood at its end.
        if (deck_.statements.empty()) {
            sink_.error({}, "the deck has no statements");
            model_.runs.clear();

        } else if (structure_statements_ > 0 || last_has_cards) {
            sink_.warning(
                stop_.loc,
                stopped_ ? "the deck has no END card; it is run once as if END stood before STOP"
                         : "the deck has no END card; it is run once as if END stood at its end",
                stop_.card);
        }

    } else if (last_has_cards) {
        sink_.warning(last.data.empty() ? diag::SourceLoc{} : last.data.front().loc,
                      "data or control cards after the last END are not followed by an END; "
                      "they are ignored",
                      last.data.empty() ? std::string() : last.data.front().card);
        model_.runs.pop_back();
    } else {
        model_.runs.pop_back();
    }
}

} // namespace csmp::sema::detail

namespace csmp::sema {

Model build_model(const cards::Deck& deck, std::vector<ast::Card>& cards,
                  const diag::Limits& limits, const DeckSubprograms& subprograms,
                  diag::Sink& sink) {
    return detail::ModelBuilder(deck, subprograms, sink, limits).build(cards);
}

} // namespace csmp::sema
