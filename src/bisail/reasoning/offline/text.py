"""Step 1 of the offline reasoner: the words. Bounds and cleans the feedback, tells other languages
apart, splits it into clauses and takes out what only sounds like a direction ("all right", "right
there": not a side).

``tokenise(feedback) -> Utterance``: ``text`` (lower case, letters, digits and ``.`` ``'`` only, one
space between words, a space at either end so phrases match on word boundaries) and ``clauses`` (the
same, one per clause, split at punctuation and at "and then" / "then" / "and" before a verb).
"""

from __future__ import annotations

import functools
import re
import unicodedata
from collections import Counter
from dataclasses import dataclass

from bisail.core.errors import ObjectiveError
from bisail.reasoning.offline import quantities, repair

MAX_CHARS = 2000
LANGUAGE_NAMES = {
    "fr": "French", "de": "German", "es": "Spanish", "it": "Italian", "pt": "Portuguese", "nl": "Dutch",
    "sv": "Swedish", "da": "Danish", "no": "Norwegian", "fi": "Finnish", "pl": "Polish", "cs": "Czech",
    "ru": "Russian", "uk": "Ukrainian", "tr": "Turkish", "ro": "Romanian", "hu": "Hungarian", "el": "Greek",
    "zh-cn": "Chinese", "zh-tw": "Chinese", "ja": "Japanese", "ko": "Korean", "ar": "Arabic", "he": "Hebrew",
    "hi": "Hindi", "ca": "Catalan", "id": "Indonesian", "vi": "Vietnamese", "th": "Thai",
}  # fmt: skip
# the detector's other languages, by name only: a guess of one of these is taken only when it is sure and no
# language above is among its guesses ("et" for short Portuguese is Portuguese; "sk" alone is Slovak)
OTHER_NAMES = {
    "af": "Afrikaans", "bg": "Bulgarian", "bn": "Bengali", "cy": "Welsh", "et": "Estonian", "fa": "Persian",
    "gu": "Gujarati", "hr": "Croatian", "kn": "Kannada", "lt": "Lithuanian", "lv": "Latvian", "mk": "Macedonian",
    "ml": "Malayalam", "mr": "Marathi", "ne": "Nepali", "pa": "Punjabi", "sk": "Slovak", "sl": "Slovenian",
    "so": "Somali", "sq": "Albanian", "sw": "Swahili", "ta": "Tamil", "te": "Telugu", "tl": "Tagalog", "ur": "Urdu",
}  # fmt: skip
# words that start a new clause after "and" / "then" (so "salt and pepper" stays one clause)
VERBS = set(
    "put set place lift raise lower move bring slide push pull keep hold go stay stir wipe clean cut slice flip "
    "turn carry avoid make use do shift press drop leave land aim work scrub mind watch stop take give tilt nudge "
    "drag shove scoot roll".split()
)
# an adverb between "and" and its verb ("and only wipe the left half", "and just lower it")
ADVERBS = set("only just also please now gently carefully slowly still simply then maybe try to".split())
# "right" that is not a side: an interjection or an intensifier ("right there", "right above")
NOT_A_SIDE = re.compile(
    r"\b(?:all right|alright|that's right|thats right|right away|right now|right then)\b"
    # a clause of only "right" and words of assent around it ("okay right", "exactly right", "right then")
    r"|^\s*(?:(?:ok|okay|yes|yeah|yep|so|well|oh|ah|um|good|great|fine|sure|exactly|perfect|quite|that's|thats)\s+)*"
    r"right(?:\s+(?:ok|okay|so|then|yes|good|now))*(?=\s*$)"
    r"|\bright(?=\s+(?:there|here|away|above|below|next|under|over|up|down|beside|behind|in front|on top|through)\b)"
    # "right in the middle", "right at the back", "right where it was": an intensifier before a place said
    # (not "to the right on the shelf", where "right" is the side)
    r"|(?<!\bthe\s)(?<!\bto\s)(?<!\byour\s)(?<!\bmy\s)(?<!\bmore\s)(?<!\bfurther\s)(?<!\bfarther\s)"
    r"\bright(?=\s+(?:in|at|on|onto|into|where|against|by|along|across|inside|around|to the edge)\b)"
    # "near" as a preposition ("stay near the middle"), not the near side ("the near side", "near me" stay)
    r"|(?<!\bthe\s)\bnear(?=\s+(?:the|a|an|its|this|that|where)\b)"
    # "left" as the verb after who did it ("you left it hanging", "you've left the edge dirty")
    r"|(?:(?<=\byou\s)|(?<=\bi\s)|(?<=\bwe\s)|(?<=\bve\s)|(?<=\bhas\s)|(?<=\bhad\s))"
    r"left(?=\s+(?:it|the|that|this|them|some|its|your|my|part|bits?|stuff|food)\b)"
)


class ReasoningError(ObjectiveError):
    """Feedback the reasoning stage cannot ground in the scene (one line: what it understood)."""


@dataclass(frozen=True)
class Utterance:
    feedback: str  # as said, stripped
    text: str  # normalised, the interjections taken out
    clauses: tuple[str, ...]  # normalised, in the order said


def normalise(text: str) -> str:
    text = unicodedata.normalize("NFKC", text).lower().replace("’", "'")
    text = re.sub(r"[^a-z0-9._' ]+", " ", text)
    return " " + re.sub(r"\s+", " ", text).strip() + " "


# "up" of a phrasal verb, no way ("it's ending up on the edge", "speed up", "wipe up the sauce")
NOT_A_WAY = re.compile(r"\b(end|ends|ended|ending|speed|speeds|hurry|clean|cleans|cleaning|wipe|wiping|mop|mopping|"
                       r"mix|mixing|mixed|mess|messing|messed|finish|finishes|finishing|finished)\s+up\b")


def _clean_side_words(clause: str) -> str:
    return normalise(NOT_A_WAY.sub(r"\1", NOT_A_SIDE.sub(" ", clause)))


def split_clauses(text: str) -> list[str]:
    """Clauses at ``, ; . ! ?`` and at "and then", "then", "and" / "but" followed by a verb."""
    parts = re.split(r"[,;!?]|\.(?!\d)|\band then\b|\bthen\b|\bafter that\b", text.lower().replace("’", "'"))
    out = []
    for part in parts:
        words = part.split()
        start = 0
        for k, w in enumerate(words):
            after = next((v for v in words[k + 1 : k + 4] if v not in ADVERBS), None)
            starts = k + 1 < len(words) and (words[k + 1] in {"separately", "also"} or after in VERBS)
            if w in ("and", "but") and starts:
                out.append(" ".join(words[start:k]))
                start = k + 1
        out.append(" ".join(words[start:]))
    return [c for c in (_clean_side_words(p) for p in out) if c.strip()]


def detect_language(text: str) -> str:
    """An ISO code of the language the words are in ("en" when they are English or too few to tell)."""
    letters = [c for c in text if c.isalpha()]
    if not letters:
        return "en"
    if sum(ord(c) > 0x24F for c in letters) > len(letters) / 2:  # mostly non-Latin script
        return _script(letters) or _langdetect(text) or "und"
    words = re.findall(r"[a-zA-Z\u00C0-\u024F']+", text)
    if len(words) < 3:
        return "en"
    code = _langdetect(text)
    # a letter only one of the languages named writes ("põe", "łyżka", "hořák"); else the detector's best
    # named guess; a detector unsure between two ("pravý hořák": Slovak or Czech) is settled by such a letter
    marked = {LETTERS[c] for c in text.lower() if c in LETTERS}
    if code is None and len(marked) == 1:
        code = next(iter(marked))
    if code is None or code == "en":
        return "en"
    code = next(iter(marked)) if len(marked) == 1 else code
    # Latin-script text: only refuse when English words are rare in it (names like "steak" are shared) and
    # no word that only English has is said ("mind the jar" is English whatever a detector guesses of 3 words)
    lower = [w.lower() for w in words]
    if any(w in ENGLISH_ONLY for w in lower):
        return "en"
    if not marked and all(_english(w) or repair.is_english(w) for w in lower):
        return "en"  # every word an English one ("mind my fingers" was guessed Danish): no other language's text
    english = sum(_english(w) for w in lower)
    return code if english <= len(words) / 3 else "en"


# scripts a language has to itself (Unicode blocks): kana is Japanese whatever Han characters are beside it
SCRIPTS = (((0x3040, 0x30FF), "ja"), ((0xAC00, 0xD7AF), "ko"), ((0x1100, 0x11FF), "ko"), ((0x4E00, 0x9FFF), "zh-cn"),
           ((0x0370, 0x03FF), "el"), ((0x0590, 0x05FF), "he"), ((0x0600, 0x06FF), "ar"), ((0x0E00, 0x0E7F), "th"),
           ((0x0900, 0x097F), "hi"))  # fmt: skip
# letters of the Latin script that only one of the named languages uses
LETTERS = {
    **dict.fromkeys("ãõ", "pt"), **dict.fromkeys("ñ¿¡", "es"), "ß": "de", **dict.fromkeys("łśżźńąę", "pl"),
    **dict.fromkeys("ğşı", "tr"), **dict.fromkeys("őű", "hu"), **dict.fromkeys("řěů", "cs"),
    **dict.fromkeys("ășț", "ro"),
}  # fmt: skip


def _script(letters: list[str]) -> str | None:
    """The language of the first script in ``SCRIPTS`` the letters are written in (None for others)."""
    for (lo, hi), code in SCRIPTS:
        if any(lo <= ord(c) <= hi for c in letters):
            return code
    return None


def _langdetect(text: str) -> str | None:
    """The detector's most likely language among those named (``LANGUAGE_NAMES``, and English)."""
    from langdetect import DetectorFactory, detect_langs
    from langdetect.lang_detect_exception import LangDetectException

    DetectorFactory.seed = 0  # langdetect samples; a fixed seed makes it deterministic
    try:
        guesses = detect_langs(text)
    except LangDetectException:
        return None
    if guesses[0].prob < 0.7:
        return None
    # sure of a language it cannot name ("et" for short Portuguese): the likeliest one named
    named = [g.lang for g in guesses if g.lang in LANGUAGE_NAMES or g.lang == "en"]
    return named[0] if named else guesses[0].lang


# function words of English that are no word of the other languages a detector names for short Latin text
ENGLISH_ONLY = frozenset(
    "the you your you're please don't it's with and this that there from should would could isn't what".split()
)
_ENGLISH: set[str] = set()


def _english_words() -> set[str]:
    """English function words and the lexicon's own words (a short word list is enough to tell
    English kitchen talk from another language's)."""
    if not _ENGLISH:
        from bisail.reasoning.offline.lexicon import lexicon

        _ENGLISH.update(
            "the a an it its is this that please to of and you your i me my so be there it's on in at for with "
            "just one now not no don't do more less bit little over under up down left right back front near far "
            "side half top bottom higher lower put set move keep stay go make cut slice stir wipe flip lift hold "
            "bring slide away toward towards from into onto off around again too very".split()
        )
        # more of English's function words: short requests are mostly these ("left, like 7 or 8 cm")
        _ENGLISH.update(
            "like or but if than then as by about some any all each both either few lot lots much many such "
            "what which who where when why how can could will would should must may might shall let's we us "
            "our they them their he she his her him was were been being has have had does did doing done yes "
            "yeah okay ok oh hey well maybe really actually instead only also still even here those these "
            "other another same own enough quite rather pretty kind sort way thing things get got try give "
            "take need want think know see look mean say said".split()
        )
        _ENGLISH.update(w for w in re.findall(r"[a-z']+", str(lexicon())) if len(w) > 2)
    return _ENGLISH


def _english(word: str) -> bool:
    """A word of ``_english_words`` or a length unit (no language's evidence: "cm" is said in all of them)."""
    return word in _english_words() or re.fullmatch(quantities.UNIT, word) is not None


@functools.cache
def lexicon_words() -> Counter[str]:
    """The words English and the lexicon use, with how often the lexicon uses them (for the typo step)."""
    from bisail.reasoning.offline.lexicon import lexicon

    counts = Counter(w for w in re.findall(r"[a-z]+", str(lexicon()).lower()) if len(w) > 1)
    counts.update(dict.fromkeys((w for w in _english_words() if w not in counts), 0))
    return counts


def tokenise(feedback: object) -> Utterance:
    """Bound and clean ``feedback``; refuse it (``ReasoningError``, one line) when it is empty, too
    long, or in another language than English."""
    if not isinstance(feedback, str) or not feedback.strip():
        raise ReasoningError("feedback: expected some words")
    if len(feedback) > MAX_CHARS:
        raise ReasoningError(f"feedback: {len(feedback)} characters, more than the {MAX_CHARS} accepted")
    stripped = "".join(c if c.isprintable() else " " for c in feedback).strip()
    if not stripped:
        raise ReasoningError("feedback: expected some words (got only control characters)")
    code = detect_language(stripped)
    if code != "en":
        name = LANGUAGE_NAMES.get(code) or OTHER_NAMES.get(code, code)
        raise ReasoningError(
            f"offline reasoning: the feedback looks {name} ({code}); the offline reasoner understands English "
            "only: say it in English, or use an LLM backend (--backend openai), which reads other languages"
        )
    # typos mended, then what the person corrected themselves on ("left, no wait, right" -> "right")
    stripped = repair.corrections(repair.spell(stripped, lexicon_words())[0])[0]
    # the words' own underscores are spaces (``deictic_<side>`` is the reasoner's own word only); amounts
    # the normalisation and the clause split would break ("½", "5-6 cm", "1,5 cm") as plain numbers
    stripped = quantities.protect(stripped.replace("_", " "))
    clauses = tuple(split_clauses(stripped))
    text = normalise(" ".join(clauses)) if clauses else normalise(stripped)
    return Utterance(stripped, text, clauses or (text,))
