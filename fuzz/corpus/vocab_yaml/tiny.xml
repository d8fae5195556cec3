<?xml version="1.0"?>
<opencv_storage>
<vocabulary>
  <k>2</k>
  <L>2</L>
  <scoringType>0</scoringType>
  <weightingType>0</weightingType>
  <nodes>
    <_><nodeId>1</nodeId>
      <parentId>0</parentId>
      <weight>0.</weight>
      <descriptor>"0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "</descriptor></_>
    <_><nodeId>2</nodeId>
      <parentId>0</parentId>
      <weight>5.0000000000000000e-01</weight>
      <descriptor>"255 255 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "</descriptor></_>
    <_><nodeId>3</nodeId>
      <parentId>1</parentId>
      <weight>1.</weight>
      <descriptor>"0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "</descriptor></_>
    <_><nodeId>4</nodeId>
      <parentId>1</parentId>
      <weight>2.</weight>
      <descriptor>"15 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 "</descriptor></_></nodes>
  <words>
    <_><wordId>0</wordId>
      <nodeId>2</nodeId></_>
    <_><wordId>1</wordId>
      <nodeId>3</nodeId></_>
    <_><wordId>2</wordId>
      <nodeId>4</nodeId></_></words></vocabulary>
</opencv_storage>
