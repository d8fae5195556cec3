%YAML:1.    descriptor:"15 0 0 0 0 0 0 0 1 0ý 0 0 0 00 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 " }
   words:
      - { woþþþþþþþþþþ { nodeId:4, parentId:1, weight:2.,
          descriptor:"15 0 0 0 0 0 0 0 1 0ý 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 " }
   words:
      - { wordId:0, nodeId:2 }
  `   - { wI:drdo1, nodeId:3 }
      - { wordId:2, nodeId:4 }
