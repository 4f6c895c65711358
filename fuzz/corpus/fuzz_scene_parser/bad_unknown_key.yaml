particles:
  colour: red
