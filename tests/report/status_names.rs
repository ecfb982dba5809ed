//! The statuses of the run records are enums; their JSON spellings are the strings the CLI
//! and Python wrote when they were `&'static str`, and each `as_str` (the text tables') agrees.

use serde::Serialize;
use towfish_opt::analysis::{EstimatedAt, StepVerdict, TowStatus};
use towfish_opt::dynamics::SettlingStatus;
use towfish_opt::model::{Objective, TranslationMode};
use towfish_opt::seakeeping::CableRunOutcome;
use towfish_opt::tuning::{GainSetLabel, SeaCheckStatus};

fn json(v: impl Serialize) -> String {
    serde_json::to_string(&v).unwrap()
}

#[test]
fn statuses_serialise_to_their_former_strings() {
    let cases = [
        (json(SettlingStatus::Settled), "settled"),
        (json(SettlingStatus::NotSettled), "not_settled"),
        (json(SettlingStatus::Chattering), "chattering"),
        (json(SettlingStatus::Departed), "departed"),
        (json(SettlingStatus::SwitchChatter), "switch_chatter"),
        (json(StepVerdict::Fine), "fine"),
        (json(StepVerdict::Coarse), "coarse"),
        (json(StepVerdict::TooStiff), "too_stiff"),
        (json(EstimatedAt::Trim), "trim"),
        (json(EstimatedAt::EndState), "end state"),
        (
            json(EstimatedAt::EndStatePitchPlane),
            "end state (pitch plane)",
        ),
        (json(SeaCheckStatus::Ok), "ok"),
        (json(SeaCheckStatus::Slack), "slack"),
        (json(SeaCheckStatus::NonFinite), "non-finite"),
        (json(SeaCheckStatus::Chattering), "chattering"),
        (json(CableRunOutcome::Ok), "ok"),
        (json(CableRunOutcome::Slack), "slack"),
        (json(CableRunOutcome::Chattering), "chattering"),
        (json(GainSetLabel::Paper), "paper"),
        (json(GainSetLabel::Settling), "settling"),
        (json(GainSetLabel::Sea), "sea"),
        (json(Objective::Settling), "settling"),
        (json(Objective::Sea), "sea"),
        (json(TranslationMode::Held), "held"),
        (json(TranslationMode::Heave), "heave"),
        (json(TranslationMode::Free), "free"),
        (json(TowStatus::BeyondMaxLength), "beyond_max_length"),
        (json(TowStatus::TooShallow), "too_shallow"),
    ];
    for (got, want) in cases {
        assert_eq!(got, format!("\"{want}\""));
    }
}

#[test]
fn text_names_agree_with_the_json_ones() {
    for s in [
        EstimatedAt::Trim,
        EstimatedAt::EndState,
        EstimatedAt::EndStatePitchPlane,
    ] {
        assert_eq!(json(s), format!("\"{}\"", s.as_str()));
    }
    for s in [
        GainSetLabel::Paper,
        GainSetLabel::Settling,
        GainSetLabel::Sea,
    ] {
        assert_eq!(json(s), format!("\"{}\"", s.as_str()));
    }
    for s in [
        CableRunOutcome::Ok,
        CableRunOutcome::Slack,
        CableRunOutcome::Chattering,
    ] {
        assert_eq!(json(s), format!("\"{}\"", s.as_str()));
    }
    for s in [Objective::Settling, Objective::Sea] {
        assert_eq!(json(s), format!("\"{}\"", s.name()));
    }
    for s in [
        TranslationMode::Held,
        TranslationMode::Heave,
        TranslationMode::Free,
    ] {
        assert_eq!(json(s), format!("\"{}\"", s.name()));
    }
    for s in [
        TowStatus::Ok,
        TowStatus::BeyondMaxLength,
        TowStatus::TooDeep,
        TowStatus::TooShallow,
        TowStatus::Overloaded,
    ] {
        assert_eq!(json(s), format!("\"{}\"", s.as_str()));
    }
}
