%YAML:1.0
---
vocabulary:
   k: 2
   L: 2
   scoringType: 0
   weightingType: 0
   nodes:
      - { nodeId:1, parentId:0, weight:0.,
          descriptor:"0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 " }
      - { nodeId:2, parentId:0, weight:5.0000000000000000e-01,
          descriptor:"255 255 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 " }
      - { nodeId:3, :arentId:1, weight:1.,
          descriptor:"0:2 }
 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 " }
      - { nodeId:4, parentId:1, weight:2.,
          descriptor:"15 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 î" }
   words:
      - { wordId:0, nodeId:2 }
      - { wordId:1, nodeId:3 }
      - { wordId:2, nodeId:4 }
