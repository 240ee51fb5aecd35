name: a
behavior: ../../../assets/behavior/paper.yaml
