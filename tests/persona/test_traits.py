from __future__ import annotations

import json

from masquerade.persona.traits import derive_lexicon, estimate_traits, shipped_lexicon


def test_the_shipped_lexicon_is_the_derivation_of_the_ipip_items(shared_data):
    items = json.loads((shared_data / "personality/ipip-neo-120/data/en/questions.json").read_text())
    assert len(items) == 120
    from importlib import resources

    shipped = json.loads((resources.files("masquerade.persona") / "lexicon.json").read_text())
    assert shipped["ipip"] == derive_lexicon(items)
    assert "public domain" in shipped["attribution"] and "Johnson" in shipped["attribution"]


def test_item_keys_and_negations_give_the_sign():
    lexicon = derive_lexicon(
        [
            {"text": "Make friends easily", "keyed": "plus", "domain": "E"},
            {"text": "Avoid crowds", "keyed": "minus", "domain": "E"},
            {"text": "Do not like poetry", "keyed": "minus", "domain": "O"},
        ]
    )
    assert lexicon["friend"] == {"extraversion": 1.0}
    assert lexicon["crowd"] == {"extraversion": -1.0}
    assert lexicon["poetri"] == {"openness": 1.0}


def test_traits_read_from_text_with_negation():
    shy = estimate_traits("A shy, quiet robot that prefers to be alone.")
    assert shy.extraversion < -0.5
    assert estimate_traits("It is not friendly at all.").agreeableness < 0
    assert estimate_traits("A friendly and helpful guide.").agreeableness > 0.5
    nervous = estimate_traits("Panics easily and is afraid of many things.")
    assert nervous.neuroticism > 0.5 and any(e.word == "afraid" for e in nervous.evidence)
    assert estimate_traits("").as_dict() == dict.fromkeys(nervous.as_dict(), 0.0)


def test_the_lexicon_covers_the_words_persona_texts_use():
    lexicon = shipped_lexicon()
    for stem in ("extrovert", "introvert", "cooper", "uncoop", "grumpi", "coward", "calm"):
        assert stem in lexicon, stem
