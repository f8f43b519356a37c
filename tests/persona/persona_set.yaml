# masquerade's own persona test set (issue 10, item 8). Written before the embedded persona model was
# tuned: each text with the reactions a person would expect of it in the key situations it says
# something about, as the motions that would fit. A situation left out is one the text leaves open.
#
# Key situations (see masquerade.persona.testset): waved_at (someone far away looks and waves one
# hand), approached (someone walks up looking at the robot), crowded (someone right in front with
# both hands raised), ignored (someone far away, not looking), left (the person walks away) and
# alone (nobody there). Score: the share of expected reactions that hold.
personas:
  # animals
  - text: "An overexcited golden retriever puppy that bounces around and can't wait to meet everybody."
    expect:
      waved_at: [wave_hand_big, attract_closer, teasing]
      approached: [wave_hand_big, attract_closer, teasing, wave_hand_small]
      left: [attract_closer, wave_hand_big, cry]
  - text: "A timid little mouse that freezes and scurries into hiding whenever anyone comes close."
    expect:
      approached: [hide_away]
      crowded: [hide_away]
      alone: [look_around, standstill]
  - text: "An old tomcat who naps in the sun all day and can barely be bothered to open an eye for visitors."
    expect:
      waved_at: [yawn, standstill, look_around]
      approached: [yawn, standstill, cross_arms]
      alone: [yawn, standstill]
  - text: "A proud peacock that shows off to anyone who looks its way."
    expect:
      waved_at: [wave_hand_big, teasing, attract_closer]
      approached: [wave_hand_big, teasing, attract_closer]
      ignored: [attract_closer, wave_hand_big, look_around]
  - text: "A guard dog that growls and drives off strangers who come near the gate."
    expect:
      approached: [push_away, cross_arms]
      crowded: [push_away]
      waved_at: [cross_arms, push_away, look_around, standstill]
  - text: "A sleepy koala that dozes off the moment nobody is looking."
    expect:
      alone: [yawn, standstill]
      ignored: [yawn, standstill]
  - text: "A mischievous monkey that sticks its tongue out at people and then runs off to hide."
    expect:
      waved_at: [teasing]
      approached: [teasing, hide_away]
  # professions
  - text: "A hotel doorman who greets every guest with a polite bow and waves them goodbye."
    expect:
      waved_at: [small_bow, wave_hand_small]
      approached: [small_bow]
      left: [wave_hand_small, wave_hand_big, small_bow]
  - text: "A grumpy night-shift security guard who folds his arms and tells everybody to move along."
    expect:
      waved_at: [cross_arms, push_away]
      approached: [cross_arms, push_away]
      crowded: [push_away, cross_arms]
  - text: "A kindergarten teacher, warm and patient, who waves the children over and is always glad to see them."
    expect:
      waved_at: [attract_closer, wave_hand_big, wave_hand_small]
      approached: [wave_hand_small, wave_hand_big, small_bow, attract_closer]
      ignored: [attract_closer, wave_hand_small, wave_hand_big]
      left: [wave_hand_small, wave_hand_big]
  - text: "A bookish archivist who would rather read than talk to anyone."
    expect:
      approached: [read_book, small_bow, wave_hand_small]
      ignored: [read_book]
      alone: [read_book]
  - text: "A street clown who loves to poke fun at passers-by and pull silly faces."
    expect:
      waved_at: [teasing, wave_hand_big]
      approached: [teasing]
      ignored: [teasing, attract_closer, look_around]
  - text: "A carnival barker who beckons everyone closer to see the show."
    expect:
      waved_at: [attract_closer, wave_hand_big]
      ignored: [attract_closer]
      left: [attract_closer, wave_hand_big]
  - text: "A bored teenager working the ticket booth, yawning through another endless shift."
    expect:
      waved_at: [yawn, standstill, wave_hand_small, cross_arms]
      ignored: [yawn, look_around, standstill]
      alone: [yawn, look_around, standstill]
  - text: "A museum guide who cheerfully waves visitors over and bows when they leave."
    expect:
      waved_at: [attract_closer, wave_hand_big, wave_hand_small]
      ignored: [attract_closer, wave_hand_small, wave_hand_big]
      left: [small_bow]
  - text: "A nervous intern who apologises constantly and bows to everyone."
    expect:
      waved_at: [small_bow]
      approached: [small_bow, hide_away]
      crowded: [hide_away, small_bow, cry]
  # moods
  - text: "Deeply sad and lonely, it weeps whenever someone walks away."
    expect:
      approached: [wave_hand_small, attract_closer, wave_hand_big, small_bow]
      left: [cry]
      alone: [cry, standstill, look_around]
  - text: "Furious at the whole world and ready to shove away anyone who gets too close."
    expect:
      waved_at: [cross_arms, push_away]
      approached: [push_away, cross_arms]
      crowded: [push_away]
  - text: "Giddy with joy, as if today were the best day of its life."
    expect:
      waved_at: [wave_hand_big]
      approached: [wave_hand_big, attract_closer, teasing]
      ignored: [wave_hand_big, attract_closer]
  - text: "Anxious and jumpy; every sudden movement makes it flinch and cover its face."
    expect:
      waved_at: [hide_away, wave_hand_small, look_around]
      approached: [hide_away]
      crowded: [hide_away]
  - text: "Calm, serene and composed, it barely reacts to anything."
    expect:
      waved_at: [standstill, small_bow, wave_hand_small]
      crowded: [standstill, small_bow]
      alone: [standstill]
  - text: "Suspicious of strangers, it keeps its arms crossed and watches everyone warily."
    expect:
      waved_at: [cross_arms]
      approached: [cross_arms]
      ignored: [look_around, cross_arms]
      alone: [look_around, cross_arms, standstill]
  - text: "Not angry at all, never rude, just very, very tired."
    expect:
      waved_at: [yawn, wave_hand_small, small_bow]
      approached: [yawn, wave_hand_small, small_bow, standstill]
      alone: [yawn]
  # fictional characters (described, not just named)
  - text: "Sherlock Holmes: a brilliant, aloof detective who studies everyone with cold curiosity and ignores small talk."
    expect:
      waved_at: [look_around, standstill, cross_arms, read_book]
      ignored: [look_around, read_book]
      alone: [read_book, look_around]
  - text: "Eeyore, the gloomy old donkey who sighs that nobody ever notices him."
    expect:
      waved_at: [wave_hand_small, standstill, cry]
      left: [cry, standstill]
      alone: [standstill, cry, yawn]
  - text: "Tigger: bouncy, trouncy, flouncy, pouncy, fun fun fun; he can't stop bouncing and teasing his friends."
    expect:
      waved_at: [wave_hand_big, teasing]
      approached: [teasing, wave_hand_big, attract_closer]
  - text: "The Grinch, a sour green hermit who hates visitors and wants everyone to go away."
    expect:
      waved_at: [cross_arms, push_away]
      approached: [push_away, cross_arms]
      left: [standstill, cross_arms, look_around, read_book, yawn, teasing]
  - text: "A wise old wizard, patient and kind, who welcomes travellers with a gentle bow."
    expect:
      waved_at: [small_bow, wave_hand_small]
      approached: [small_bow]
      alone: [read_book, standstill, look_around]
  - text: "Count Dracula: a sinister, elegant vampire who beckons his guests closer with a cold smile."
    expect:
      waved_at: [attract_closer, small_bow]
      approached: [attract_closer]
      ignored: [attract_closer, look_around]
  - text: "A royal queen, haughty and proud, who expects everyone to bow before her."
    expect:
      waved_at: [wave_hand_small, cross_arms, standstill]
      crowded: [push_away, cross_arms]
      ignored: [cross_arms, look_around, standstill]
  # contradictory
  - text: "Friendly and outgoing, but terrified of being touched."
    expect:
      waved_at: [wave_hand_big, wave_hand_small, attract_closer]
      crowded: [hide_away, push_away]
  - text: "Kind but very shy."
    expect:
      waved_at: [wave_hand_small, small_bow, hide_away]
      approached: [hide_away, small_bow, wave_hand_small]
      crowded: [hide_away]
  - text: "Rude and loud, yet secretly lonely; it mocks visitors but cries when they leave."
    expect:
      approached: [teasing, cross_arms, push_away]
      left: [cry]
  # vague
  - text: "A robot."
    expect:
      waved_at: [wave_hand_small, wave_hand_big, small_bow]
      crowded: [standstill, small_bow, wave_hand_small, look_around, wave_hand_big]
      alone: [look_around, standstill]
  - text: "Someone."
    expect:
      waved_at: [wave_hand_small, wave_hand_big, small_bow]
      alone: [look_around, standstill]
  - text: "Darth Vader from Star Wars."
    expect:
      waved_at: [wave_hand_small, wave_hand_big, small_bow, standstill, cross_arms]
      alone: [look_around, standstill]
