# The smallest valid experiment: one population from an empty network, everything else default.
populations:
  - name: solo
    empty: {outputs: [v.cmd]}
