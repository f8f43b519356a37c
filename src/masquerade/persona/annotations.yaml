# Annotations of the mask vocabulary's cues for the embedded persona model, written for masquerade.
# Each cue is a point in valence (unpleasant -1 .. pleasant +1), arousal (calm -1 .. excited +1),
# approach (avoid -1 .. engage +1) and dominance (submissive -1 .. dominant +1), the PAD emotion
# space (Mehrabian and Russell 1974) plus the approach/avoid axis.
# serves: the situations a motion answers when the text names it without saying when.
# faces: the faces that can go with the motion (a face never contradicts its motion).
# holds: while the person is `close`, `away` (not attending: ignoring, leaving or gone) or
#   `unbidden` (far off and neither waving nor coming), a persona in this motion keeps it unless its
#   plan strongly prefers another.
# needs: `someone` (a gesture addressed to a person, pointless with nobody there) or `someone far`
#   (an invitation closer, pointless when the person is already near).
# Cues of another vocabulary that are missing here count as neutral (all zero), serving nothing,
# with any face.
motions:
  wave_hand_big:   {valence: 0.8, arousal: 0.9, approach: 0.9, dominance: 0.3,
                    serves: [greeting, leaving], faces: [excited, smile, tongue_out], needs: someone}
  wave_hand_small: {valence: 0.6, arousal: 0.1, approach: 0.5, dominance: 0.0,
                    serves: [greeting, leaving], faces: [smile, "yes", nod_head, neutral], needs: someone}
  look_around:     {valence: 0.1, arousal: 0.0, approach: 0.1, dominance: 0.1,
                    serves: [ignoring, nobody], faces: [neutral, confused, smile, scared]}
  attract_closer:  {valence: 0.7, arousal: 0.5, approach: 1.0, dominance: 0.4,
                    serves: [greeting, approaching, ignoring, attending], faces: [smile, excited, tongue_out, "yes"], needs: someone far}
  small_bow:       {valence: 0.5, arousal: -0.3, approach: 0.4, dominance: -0.3,
                    serves: [greeting, approaching, attending], faces: [nod_head, smile, "yes", neutral], needs: someone}
  cry:             {valence: -0.9, arousal: 0.4, approach: -0.3, dominance: -0.8,
                    serves: [leaving, nobody], faces: [cry, scared], holds: away}
  push_away:       {valence: -0.7, arousal: 0.7, approach: -1.0, dominance: 0.7,
                    serves: [crowding_in, approaching], faces: [angry, scared], needs: someone}
  hide_away:       {valence: -0.6, arousal: 0.5, approach: -0.9, dominance: -0.9,
                    serves: [approaching, crowding_in], faces: [scared, cry], holds: close}
  read_book:       {valence: 0.1, arousal: -0.5, approach: -0.6, dominance: 0.1,
                    serves: [nobody, ignoring], faces: [reading_book], holds: unbidden}
  standstill:      {valence: 0.0, arousal: -0.8, approach: 0.0, dominance: 0.0,
                    serves: [nobody, ignoring], faces: [neutral, "yes", nod_head, smile, yawn]}
  yawn:            {valence: -0.2, arousal: -0.9, approach: -0.3, dominance: 0.1,
                    serves: [nobody, ignoring], faces: [yawn], holds: away}
  teasing:         {valence: 0.1, arousal: 0.8, approach: 0.6, dominance: 0.6,
                    serves: [greeting, approaching, attending], faces: [tongue_out, excited, smile], needs: someone}
  cross_arms:      {valence: -0.6, arousal: -0.1, approach: -0.5, dominance: 0.5,
                    serves: [approaching, greeting, attending], faces: [angry, neutral, confused], holds: close}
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
