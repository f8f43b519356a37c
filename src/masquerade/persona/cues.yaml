# Behaviour cues for the embedded persona model (masquerade.persona.traits.find_cues).
# Written for masquerade (MIT licence, like the rest of its code and data); no third-party source.
#
# motions / faces: phrases that name or paraphrase a cue of the mask vocabulary. Words are matched
# by their Snowball stems (so "bows", "bowing", "bowed" are all "bow"), and up to two other words
# may stand between the words of a phrase ("waves the children over"). `a|b` lists alternatives the
# persona's affect chooses between (a "wave" is big when excited, small when polite).
# situations: phrases that tie a cue named in the same part of a sentence to the situations it
# answers ("hides whenever anyone gets near" → hide when approaching or crowded). The situations are
# the appraisal's: greeting, approaching, attending, ignoring, leaving, crowding_in, nobody.
motions:
  attract_closer@greeting|approaching|ignoring|attending: ["beckon closer", "beckons closer", "wave closer"]
  small_bow: [bow, bows, curtsy, curtsey, kowtow, genuflect, "bend at the waist", "tip his hat", "tip her hat",
              "doff his hat", "bob of the head", salaam, obeisance]
  hide_away: [hide, hiding, hideaway, cower, cowering, scurry, scurries, "run off", "runs away", "run away", vanish,
              disappear, flee, "shrink away", "shrink back", cringe, flinch, "duck behind", "duck away",
              "take cover", "cover face", "covers eyes", "cover eyes", "hide face", "curl up", "into hiding",
              burrow, skulk, "back away", "shy away", recoil, "play dead"]
  cry: [cry, cries, crying, weep, weeps, weeping, sob, sobs, sobbing, tears, tearful, "burst into tears",
        wail, whimper, blubber, snivel, bawl, "tear up", teary, lament, "break down"]
  attract_closer: [beckon, beckons, "wave over", "waves over", "call over", "calls over", "invite closer",
                   "invite in", "come closer", "come hither", "come here", "draw in", "draw closer", lure,
                   entice, summon, "wave in", "usher in", "bring closer", "pull closer", "gesture closer",
                   "gesture over", "call in", "draw crowd", "draw the crowd", "invite everyone", "invite people",
                   "roll up", "step right up"]
  push_away: [shove, shoves, "push away", "pushes away", "push back", "push off", "drive off", "drives off",
              "drive away", "chase away", "chase off", "send away", "send packing", repel, "fend off",
              "keep away", "keep at bay", "keep at arm length", shoo, "scare off", "scare away", "fight off",
              "ward off", "get lost", "go away", "back off", "keep out", "turn away", "push aside", "brush off",
              "throw out", "kick out", "run off strangers"]
  read_book: [read, reads, reading, book, books, novel, "bury nose", "nose in a book", page, pages, tome, poetry,
              scripture, newspaper, manuscript, "leaf through", bookworm, bookish, library, librarian, scholar, study, studies]
  yawn: [yawn, yawns, yawning, nap, naps, napping, doze, dozes, dozing, "doze off", "nod off", sleep, sleeps,
         sleeping, sleepy, snooze, snoozing, slumber, drowsy, "drift off", "fall asleep", asleep, siesta, snore,
         hibernate, "half asleep", stretch, tired, weary, exhausted, fatigued, bored, boredom]
  teasing: [tease, teases, teasing, mock, mocks, mocking, "poke fun", "make fun", taunt, jeer, ridicule, prank,
            pranks, prankster, "pull faces", "pull silly faces", "make faces", "stick tongue out",
            "sticks tongue out", "tongue out", "thumb nose", "play tricks", "play pranks", trick, tricks,
            "pull leg", heckle, razz, rib, goof, goofs, "clown around", "fool around", "monkey around", mimic,
            imitate, "blow raspberries", cheeky, mischief, mischievous, impish, "play jokes", "practical joke"]
  wave_hand_big|wave_hand_small: [wave, waves, waving, "wave hello", hail]
  wave_hand_big: ["wave wildly", "wave both arms", "wave arms", "wave excitedly", "wave enthusiastically",
                  "jump for joy", "jump up and down", "flail arms", "arms in the air", hooray, "big wave"]
  wave_hand_small: [salute, salutes, "wave politely", "small wave", "polite wave", "royal wave", "wave gently", "little wave"]
  wave_hand_small@leaving: ["wave goodbye", "waves goodbye", "wave farewell", "wave bye", "wave off", "see off"]
  cross_arms: ["cross arms", "crosses arms", "crossed arms", "arms crossed", "fold arms", "folds arms",
               "folded arms", "arms folded", "arms akimbo", "hands on hips", "stand with arms", "refuse",
               "refuses", "unimpressed", "tap foot", "tut", "scoff", "harrumph", "humph"]
  look_around: ["look around", "looks around", "glance around", "gaze around", "peer around", "peek around",
                "scan the room", scan, scans, survey, surveys, observe, observes, "look about", explore,
                explores, sniff, sniffs, wander, wanders, "keep watch", "keep an eye", "watch everyone", "watches everyone", "watch people",
                lookout, "take in", study everyone, "look everywhere", inspect, investigate, nosy, snoop]
  standstill: [still, motionless, "stand still", "stands still", "stand guard", statue, immobile, frozen,
               freeze, freezes, unmoving, "barely move", "not move", "does nothing", "do nothing",
               "stand there", "stands there", "stand at attention", stoic, impassive, expressionless,
               "poker face", "neutral face", "blank face", "straight face", "barely react", "barely reacts",
               meditate, meditates, meditation, "stock still", "stand firm", "stands firm", "stand his ground",
               "stands his ground", "stand her ground", "hold ground", "holds ground", "remain calm",
               "remains calm", "stay calm", "stays calm", "keep calm", "keeps calm", "keep cool", "keeps cool"]
faces:
  smile: [smile, smiles, smiling, grin, grins, grinning, beam, beams, beaming]
  angry: [frown, frowns, frowning, scowl, scowls, scowling, glare, glares, glaring, growl, growls, snarl, snarls,
          "bare teeth", grimace]
  scared: [tremble, trembles, trembling, shiver, shivers, quake, quakes, "wide eyed", gasp, gasps, shudder]
  excited: [squeal, squeals, "light up", "lights up", sparkle, sparkles]
  confused: [puzzled, baffled, bewildered, perplexed, "scratch head", "scratches head", befuddled]
  tongue_out: ["stick tongue out", "sticks tongue out", "tongue out", "blow raspberries", lick, licks, licking]
  nod_head: [nod, nods, nodding]
  "yes": [agree, agrees, "say yes", "says yes", approve, approves]
  neutral: ["neutral face", "blank face", "poker face", "straight face", expressionless, impassive]
situations:
  greeting|approaching: [greet, greets, greeting, welcome, welcomes, welcoming, receive, receives, meet, meets,
                         meeting, "say hello", "says hello", hello, "hi", arrival, arrive, arrives, visitor,
                         visitors, guest, guests, newcomer, newcomers, traveller, travellers, customer, customers]
  greeting: ["wave at", "waves at", "waved at", "wave to", "waves to", "waved to", "hails", "when greeted",
             "says hi"]
  approaching|crowding_in: [near, nearby, "get near", "gets near", "come near", "comes near", "draw near",
                            "draws near", close, closer, "come close", "comes close", "gets close",
                            approach, approaches, approaching, "come up", "comes up", "walk up", "walks up",
                            "come toward", "comes toward", "anyone come", "someone come", "step forward",
                            "come by", "comes by", stranger, strangers, intruder,
                            intruders, trespasser, trespassers]
  crowding_in: ["too close", "too near", touch, touched, touches, touching, crowd, crowds, crowded, crowding,
                surround, surrounds, surrounded, "in face", "personal space", grab, grabs, hug, hugs, pet,
                petted, poke, pokes, swarm, mob, mobbed, "sudden movement", "sudden movements", corner,
                cornered, loom, looms, "under pressure", "pressed"]
  attending: ["look at", "looks at", "stare at", "stares at", "watch it", "pay attention", "notice",
              "notices", "looks its way", "looks his way", "looks her way", "eye contact", "look its way"]
  ignoring|nobody: ["nobody looking", "nobody is looking", "no one looking", "no one is looking",
                    "not looking", "when ignored", "ignored", "unnoticed", "nobody notices", "no one notices",
                    "nobody watching", "no one watching", "unwatched", "between visitors", "quiet moments",
                    "slow moments"]
  ignoring|approaching: [passer, passers, "passers by", passerby, "people passing", "passing by"]
  ignoring: [ignore, ignores, "ignore it", "looks away", "look away", "walk past", "walks past", "pass by",
             "passes by"]
  leaving: [leave, leaves, leaving, goodbye, goodbyes, farewell, farewells, bye, "walk away", "walks away",
            "walk off", "walks off", depart, departs, departure, "go home", "goes home", "walk out", exit,
            "turn their back", "turns their back", abandon, abandoned, "left behind", "see off", "sees off",
            "once gone", "when gone"]
  nobody: [alone, "by itself", "by himself", "by herself", "on its own", "on his own", "on her own", nobody,
           "no one", "noone", empty, "all day", "all night", solitude, lonely, lonesome, "idle", "free time",
           "spare time", "to itself", "to himself", "to herself", "rather", "in the sun", "in peace"]
