# Affective annotations of the mask vocabulary's cues for the offline persona infuser, written for
# masquerade. Each cue is a point in valence (unpleasant -1 .. pleasant +1), arousal (calm -1 ..
# excited +1), approach (avoid -1 .. engage +1) and dominance (submissive -1 .. dominant +1), the
# PAD emotion space (Mehrabian and Russell 1974) plus the approach/avoid axis. `meaning` groups
# motions that say the same thing, so a persona picks motions of different meanings.
# Cues of another vocabulary that are missing here count as neutral (all zero).
motions:
  wave_hand_big:   {valence: 0.8, arousal: 0.9, approach: 0.9, dominance: 0.3, meaning: hail}
  wave_hand_small: {valence: 0.6, arousal: 0.1, approach: 0.5, dominance: 0.0, meaning: greet}
  look_around:     {valence: 0.1, arousal: 0.0, approach: 0.1, dominance: 0.1, meaning: explore}
  attract_closer:  {valence: 0.7, arousal: 0.5, approach: 1.0, dominance: 0.4, meaning: invite}
  small_bow:       {valence: 0.5, arousal: -0.3, approach: 0.4, dominance: -0.3, meaning: acknowledge}
  cry:             {valence: -0.9, arousal: 0.4, approach: -0.3, dominance: -0.8, meaning: distress}
  push_away:       {valence: -0.7, arousal: 0.7, approach: -1.0, dominance: 0.7, meaning: reject}
  hide_away:       {valence: -0.6, arousal: 0.5, approach: -0.9, dominance: -0.9, meaning: withdraw}
  read_book:       {valence: 0.1, arousal: -0.5, approach: -0.6, dominance: 0.1, meaning: absorbed}
  standstill:      {valence: 0.0, arousal: -0.8, approach: 0.0, dominance: 0.0, meaning: idle}
  yawn:            {valence: -0.2, arousal: -0.9, approach: -0.3, dominance: 0.1, meaning: bored}
  teasing:         {valence: 0.1, arousal: 0.8, approach: 0.6, dominance: 0.6, meaning: mock}
  cross_arms:      {valence: -0.6, arousal: -0.1, approach: -0.5, dominance: 0.5, meaning: refuse}
faces:
  neutral:      {valence: 0.0, arousal: -0.6, approach: 0.0, dominance: 0.0}
  smile:        {valence: 0.7, arousal: 0.2, approach: 0.5, dominance: 0.1}
  cry:          {valence: -0.9, arousal: 0.4, approach: -0.3, dominance: -0.8}
  angry:        {valence: -0.7, arousal: 0.7, approach: -0.4, dominance: 0.7}
  scared:       {valence: -0.6, arousal: 0.6, approach: -0.8, dominance: -0.9}
  excited:      {valence: 0.8, arousal: 0.9, approach: 0.7, dominance: 0.3}
  reading_book: {valence: 0.1, arousal: -0.5, approach: -0.6, dominance: 0.1}
  confused:     {valence: -0.2, arousal: 0.2, approach: -0.1, dominance: -0.4}
  "yes":        {valence: 0.5, arousal: -0.1, approach: 0.3, dominance: 0.0}
  tongue_out:   {valence: 0.2, arousal: 0.7, approach: 0.5, dominance: 0.5}
  yawn:         {valence: -0.2, arousal: -0.9, approach: -0.3, dominance: 0.1}
  nod_head:     {valence: 0.4, arousal: -0.2, approach: 0.3, dominance: -0.1}
