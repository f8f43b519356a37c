# The MASK vocabulary (Park et al., RA-L 2024, Table I): the robot's motions and faces and the
# observation factors of a person. Descriptions are written here; they are what the persona
# infuser shows the language model.
name: mask
motions:
  - name: wave_hand_big
    description: wave one arm high over the head, big and eager, to greet from afar
  - name: wave_hand_small
    description: a small, polite wave of the hand at chest height
  - name: look_around
    description: turn the head and waist slowly to look around the room, curious or bored
  - name: attract_closer
    description: beckon with the hand, inviting the person to come closer
  - name: small_bow
    description: a short, polite bow of the upper body and head
  - name: cry
    description: hands to the face, shoulders shaking, sobbing
  - name: push_away
    description: both palms pushed forward, telling the person to keep away
  - name: hide_away
    description: lean back and cover the face with the arms, hiding from the person
  - name: read_book
    description: hold an imaginary book in both hands and read it, absorbed and ignoring others
  - name: standstill
    description: stand still and calm, only breathing
  - name: yawn
    description: stretch the arms and yawn, bored or sleepy
  - name: teasing
    description: hands at the head like ears, wiggling, mocking the person playfully
  - name: cross_arms
    description: fold the arms across the chest, closed and unimpressed
faces:
  - name: neutral
    description: a calm face with no particular emotion
  - name: smile
    description: a friendly, happy smile
  - name: cry
    description: tears, a sad crying face
  - name: angry
    description: frowning brows, an angry face
  - name: scared
    description: wide eyes and open mouth, frightened
  - name: excited
    description: big eyes and a wide open smile, thrilled
  - name: reading_book
    description: eyes lowered as if reading a book
  - name: confused
    description: tilted brows, puzzled
  - name: "yes"
    description: an agreeing face, eyes closed in assent
  - name: tongue_out
    description: sticking the tongue out, cheeky
  - name: yawn
    description: a wide yawning mouth, sleepy
  - name: nod_head
    description: a nodding face, acknowledging the person
factors:
  - name: raised_hands
    description: number of hands the person raises above nose level
    values: ["0", "1", "2"]
    wording:
      "0": with no hand raised
      "1": with one hand raised to head height
      "2": with both hands raised to head height
  - name: distance
    description: whether the person is close to the robot or far from it
    values: [close, far]
    wording: {close: close to you, far: far away}
  - name: gaze
    description: whether the person looks at the robot
    values: [gaze, no_gaze]
    wording: {gaze: looking at you, no_gaze: looking elsewhere}
  - name: hand_velocity
    description: whether the person waves a raised hand
    values: [waving, not_waving]
    wording: {waving: waving a raised hand, not_waving: not waving}
  - name: approaching
    description: whether the person walks toward the robot, stands, or walks away
    values: [approach, static, leave]
    wording: {approach: walking toward you, static: standing still, leave: walking away}
# A wave is a raised hand moving to and fro (the perception measures it only on a raised hand), so
# nobody waves with no hand raised. Behaviour databases still hold these 12 rows, each the same as the
# row of the observation read_as gives.
impossible:
  - when: {raised_hands: "0", hand_velocity: waving}
    reason: a wave is to-and-fro motion of a raised hand, so with no hand raised nobody is waving
    read_as: {hand_velocity: not_waving}
