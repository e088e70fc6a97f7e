<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000203" rootId="1000339" dataRevision="d4d54143-4cb6-4d7e-a91c-39da440ed7b7">
 <object type="MazeWorld" name="maze" id="1000340">
  <section class="NavigationWorld">
   <double name="trainingNoise">0</double>
   <double name="evaluationNoise">0</double>
   <int name="positionCount">64</int>
   <int name="actionCount">4</int>
  </section>
  <section class="MazeWorld">
   <int name="width">8</int>
   <int name="height">8</int>
   <double name="loopFraction">0.15</double>
   <int64 name="seed">3</int64>
   <string name="mazeText">#################
#           #   #
##### # ### # # #
#         #   # #
# ### ### ##### #
#   #   # #   # #
### ### # # # # #
#   #   #   # # #
# # # ### ### # #
# #       # # # #
# # ##### # # # #
#       # #     #
# # ### # # ### #
# # #   # # #   #
# # # ### ### ###
#   #   #       #
#################
</string>
  </section>
 </object>
 <object type="HnnExperiment" name="hnn-maze" id="1000341">
  <section class="HnnExperiment">
   <reference name="world" id="1000340"/>
   <string name="experimentType">hnn-maze</string>
   <string name="description">Figs. 4.5/4.6: one 8 x 8 maze with loops, an HNN with 64, 32 and 12 states per level (12 soft regions at level 2, as in Fig. 4.6)</string>
   <int name="worlds">1</int>
   <ints name="levels">64 32 12</ints>
   <int64 name="trainingSteps">70000</int64>
   <int64 name="evaluationInterval">2000</int64>
   <int64 name="phaseTwoStart">35000</int64>
   <double name="destinationWeight">0.9</double>
   <double name="actionInstructorRate">0.05</double>
   <double name="messageCutoff">0</double>
   <int name="randomActions">3</int>
   <int name="stepsPerGoal">72</int>
   <int64 name="seed">1</int64>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
