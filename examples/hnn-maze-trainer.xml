<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000204" rootId="1000342" dataRevision="dad89bb5-3e9c-44ef-a0ef-f1117f5e9e42">
 <object type="MazeWorld" name="maze" id="1000343">
  <section class="NavigationWorld">
   <double name="trainingNoise">0</double>
   <double name="evaluationNoise">0</double>
   <int name="positionCount">36</int>
   <int name="actionCount">4</int>
  </section>
  <section class="MazeWorld">
   <int name="width">6</int>
   <int name="height">6</int>
   <double name="loopFraction">0.15</double>
   <int64 name="seed">5</int64>
   <string name="mazeText">#############
#       #   #
# # # ### # #
# # #     # #
# # ####### #
# #         #
# # ##### # #
# #       # #
# # # ### # #
# # #   #   #
# ##### # ###
#       #   #
#############
</string>
  </section>
 </object>
 <object type="FactorGraph" name="hnn" id="1000344">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-12,maxiter=200,damping=0,threads=1,loopy=1]</string>
  </section>
  <object type="HnnPositionNode" name="position" id="1000345">
   <section class="Node">
    <point name="position" x="0" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="destination" id="1000346">
   <section class="Node">
    <point name="position" x="680" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnActionNode" name="A" id="1000347">
   <section class="Node">
    <point name="position" x="170" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">4</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(0)" id="1000348">
   <section class="Node">
    <point name="position" x="0" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(0)" id="1000349">
   <section class="Node">
    <point name="position" x="680" y="-0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(0)" id="1000350">
   <section class="Node">
    <point name="position" x="340" y="-0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnInstructionNode" name="g(0)" id="1000351">
   <section class="Node">
    <point name="position" x="340" y="-150"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(1)" id="1000352">
   <section class="Node">
    <point name="position" x="0" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(1)" id="1000353">
   <section class="Node">
    <point name="position" x="680" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(1)" id="1000354">
   <section class="Node">
    <point name="position" x="340" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnInstructionNode" name="g(1)" id="1000355">
   <section class="Node">
    <point name="position" x="340" y="-450"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(2)" id="1000356">
   <section class="Node">
    <point name="position" x="0" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(2)" id="1000357">
   <section class="Node">
    <point name="position" x="680" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(2)" id="1000358">
   <section class="Node">
    <point name="position" x="340" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(-1)" id="1000359">
   <section class="Node">
    <point name="position" x="0" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000348"/>
    <reference name="variable1" id="1000345"/>
    <ints name="shape">36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(-1)" id="1000360">
   <section class="Node">
    <point name="position" x="680" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000349"/>
    <reference name="variable1" id="1000346"/>
    <ints name="shape">36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(0)" id="1000361">
   <section class="Node">
    <point name="position" x="0" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000352"/>
    <reference name="variable1" id="1000348"/>
    <ints name="shape">18 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(0)" id="1000362">
   <section class="Node">
    <point name="position" x="680" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000353"/>
    <reference name="variable1" id="1000349"/>
    <ints name="shape">18 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(1)" id="1000363">
   <section class="Node">
    <point name="position" x="0" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000356"/>
    <reference name="variable1" id="1000352"/>
    <ints name="shape">6 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(1)" id="1000364">
   <section class="Node">
    <point name="position" x="680" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000357"/>
    <reference name="variable1" id="1000353"/>
    <ints name="shape">6 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(2)" id="1000365">
   <section class="Node">
    <point name="position" x="510" y="-600"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000358"/>
    <reference name="variable1" id="1000357"/>
    <ints name="shape">6 6</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">2</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnInstructorNode" name="F(1)" id="1000366">
   <section class="Node">
    <point name="position" x="170" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000355"/>
    <reference name="variable1" id="1000352"/>
    <reference name="variable2" id="1000358"/>
    <ints name="shape">18 18 6</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(1)" id="1000367">
   <section class="Node">
    <point name="position" x="510" y="-300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000354"/>
    <reference name="variable1" id="1000353"/>
    <reference name="variable2" id="1000355"/>
    <ints name="shape">18 18 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnInstructorNode" name="F(0)" id="1000368">
   <section class="Node">
    <point name="position" x="170" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000351"/>
    <reference name="variable1" id="1000348"/>
    <reference name="variable2" id="1000354"/>
    <ints name="shape">36 36 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(0)" id="1000369">
   <section class="Node">
    <point name="position" x="510" y="-0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000350"/>
    <reference name="variable1" id="1000349"/>
    <reference name="variable2" id="1000351"/>
    <ints name="shape">36 36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnActionInstructorNode" name="G" id="1000370">
   <section class="Node">
    <point name="position" x="170" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000347"/>
    <reference name="variable1" id="1000348"/>
    <reference name="variable2" id="1000350"/>
    <ints name="shape">4 36 36</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="HnnTrainer" name="hnn trainer" id="1000371">
  <section class="HnnTrainer">
   <reference name="graph" id="1000344"/>
   <reference name="world" id="1000343"/>
   <int64 name="trainingSteps">70000</int64>
   <int64 name="evaluationInterval">2000</int64>
   <int64 name="phaseTwoStart">35000</int64>
   <int name="randomActions">3</int>
   <int name="stepsPerGoal">72</int>
   <int64 name="seed">1</int64>
   <int64 name="stepsTrained">0</int64>
  </section>
  <object type="HnnMapTrainer" name="train V(-1)" id="1000372">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000359"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.005</double>
    <double name="decayPhaseOne">0.01</double>
    <double name="decayPhaseTwo">0.01</double>
    <double name="incrementPhaseOne">0.006</double>
    <double name="incrementPhaseTwo">0.0002</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(-1)" id="1000373">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000360"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.005</double>
    <double name="decayPhaseOne">0.1</double>
    <double name="decayPhaseTwo">0.1</double>
    <double name="incrementPhaseOne">0.006</double>
    <double name="incrementPhaseTwo">0.0002</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train V(0)" id="1000374">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000361"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.002</double>
    <double name="decayPhaseOne">0.88</double>
    <double name="decayPhaseTwo">0.4</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(0)" id="1000375">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000362"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.002</double>
    <double name="decayPhaseOne">0.88</double>
    <double name="decayPhaseTwo">0.4</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train V(1)" id="1000376">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000363"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.001</double>
    <double name="decayPhaseOne">0.95</double>
    <double name="decayPhaseTwo">0.6</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(1)" id="1000377">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000364"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.001</double>
    <double name="decayPhaseOne">0.95</double>
    <double name="decayPhaseTwo">0.6</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train F(0)" id="1000378">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000368"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.00015</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train F(1)" id="1000379">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000366"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.003</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train G" id="1000380">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000370"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.05</double>
   </section>
  </object>
 </object>
 <gui/>
</fgcontrol-setup>
