# bad input case (tests/bad_inputs/cases.txt)
a: 1.0
lambda_table: [[20, 0.15]]
classes:
  - {name: c0, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c1, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c2, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c3, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c4, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c5, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c6, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c7, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c8, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c9, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c10, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c11, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c12, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c13, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c14, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c15, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
  - {name: c16, kind: achromatic, strict: {int: [0, 10]}, loose: {int: [0, 20]}}
