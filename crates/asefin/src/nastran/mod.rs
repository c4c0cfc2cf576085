//! asefin to MSC Nastran: the flutter results printed as Nastran's f06 FLUTTER SUMMARY
//! ([`flutter_summaries`], `asefin flutter --format nastran`), flutter schedules as a deck's
//! FLUTTER/FLFACT cards (`[flutter]`), and the p-k analysis of
//! the model over its schedule ([`scheduled_flutter`]), and the fin as SOL 103 / SOL 145 decks
//! ([`export_decks`], `asefin export nastran`; the card mapping is asefin-nastran's `fin_write`). The readers,
//! writers and the f06 layout are asefin-nastran's; this module maps asefin's results and model
//! onto them.

pub mod export;
mod flutter;

pub use export::{NastranDecks, export_decks, export_schedule};

pub use flutter::{SummaryOptions, flutter_summaries, scheduled_flutter, scheduled_summaries};
