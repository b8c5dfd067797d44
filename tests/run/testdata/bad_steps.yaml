# A broken experiment for the CLI error test: line 5 has a non-numeric step count.
populations:
  - {name: solo, empty: {outputs: [v.cmd]}}
evaluation:
  steps: many
